"""Builds crazyflie-firmware's Python bindings (cffirmware) with the quadsmc app compiled in.

Three steps, all in a work folder (the firmware checkout is only read):

1. ``build_firmware``: the app built into the cf2 firmware by the firmware's own Kbuild, as the
   app's README does it. This proves it builds, gives its size, and writes the ``autoconf.h`` of
   that configuration (the out-of-tree controller selected), which the bindings need.
2. ``write_interface``: the firmware's ``bindings/cffirmware.i`` with ``quadsmc_oot.i`` appended
   (the out-of-tree controller's three entry points), run through SWIG.
3. ``compile_module``: the sources the firmware's ``bindings/setup.py`` lists, compiled with its
   flags (``-DUNIT_TEST_MODE``), plus the app's sources (``quadsmc_controller.c`` through
   ``quadsmc_controller_params.c``, which adds the setter of its mass parameter) and quadsmc's C API, linked into
   ``_cffirmware``: the firmware's controllers, power distribution and the app in one module.
"""

import ast
import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig
from concurrent.futures import ThreadPoolExecutor

HERE = pathlib.Path(__file__).resolve().parent
APP = HERE.parent  # examples/crazyflie
QUADSMC_ROOT = APP.parent.parent

APP_FILES = ("Makefile", "Kbuild", "app-config", "src")
# quadsmc_controller.c through loop/quadsmc_controller_params.c, which adds its parameter setter.
APP_SOURCES = (HERE / "quadsmc_controller_params.c", APP / "src/quadsmc_app.c", APP / "src/quadsmc_c_api.cpp")
# The app's Kbuild flags for Eigen (src/Kbuild), the same on the host.
EIGEN_FLAGS = ("-I/usr/include/eigen3", "-DEIGEN_MAX_STATIC_ALIGN_BYTES=0", "-DEIGEN_NO_DEBUG", "-DEIGEN_NO_MALLOC")


class BuildError(RuntimeError):
    """A step failed; the message names it and where its log is."""


def run(command, log, cwd=None):
    """Runs a command with its output in ``log``; raises BuildError naming both on failure."""
    env = dict(os.environ)
    if cwd is not None:
        env["PWD"] = str(cwd)  # the firmware's oot.mk reads $(PWD), which a changed directory does not set
    with open(log, "ab") as out:
        out.write(("$ " + " ".join(str(c) for c in command) + "\n").encode())
        out.flush()
        result = subprocess.run([str(c) for c in command], cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT)
    if result.returncode != 0:
        raise BuildError(f"{command[0]} failed (exit {result.returncode}): see {log}")


def firmware_commit(firmware):
    """The checkout's commit, or 'unknown' when it is no git checkout."""
    result = subprocess.run(["git", "-C", str(firmware), "rev-parse", "--short=8", "HEAD"], capture_output=True,
                            text=True)
    return result.stdout.strip() if result.returncode == 0 else "unknown"


def check_firmware(firmware):
    """Raises BuildError saying what is missing when ``firmware`` is not a usable checkout."""
    needed = {
        "bindings/cffirmware.i": "a crazyflie-firmware checkout",
        "bindings/setup.py": "a crazyflie-firmware checkout with the setuptools bindings (2025 or later)",
        "tools/make/oot.mk": "a crazyflie-firmware checkout",
        "vendor/CMSIS/CMSIS/DSP/Include/arm_math.h": "its submodules (git submodule update --init --recursive)",
        "vendor/FreeRTOS/include/FreeRTOS.h": "its submodules (git submodule update --init --recursive)",
    }
    for path, what in needed.items():
        if not (firmware / path).exists():
            raise BuildError(f"{firmware}: no {path}: this needs {what}")
    for tool in ("make", "swig", "gcc", "g++", "arm-none-eabi-gcc"):
        if shutil.which(tool) is None:
            raise BuildError(f"{tool} not found: the README's install line installs it (swig: apt-get install swig)")


def build_firmware(firmware, work, jobs, log):
    """The app built into the cf2 firmware in ``work/app``; returns the firmware's size line."""
    app = work / "app"
    if app.exists():
        shutil.rmtree(app)
    app.mkdir(parents=True)
    for name in APP_FILES:
        source = APP / name
        (shutil.copytree if source.is_dir() else shutil.copy2)(source, app / name)
    run(["make", f"CRAZYFLIE_BASE={firmware}", f"OOT={app}", f"QUADSMC_ROOT={QUADSMC_ROOT}", f"-j{jobs}"], log, cwd=app)
    size = [line for line in log.read_text(errors="replace").splitlines() if line.startswith("Flash |")]
    return size[-1] if size else ""


def setup_lists(firmware):
    """``include`` and ``fw_sources`` of the firmware's bindings/setup.py, and the Extension's flags."""
    tree = ast.parse((firmware / "bindings/setup.py").read_text())
    lists = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name):
            if node.targets[0].id in ("include", "fw_sources"):
                lists[node.targets[0].id] = ast.literal_eval(node.value)
        if isinstance(node, ast.keyword) and node.arg == "extra_compile_args":
            lists["flags"] = ast.literal_eval(node.value)
    missing = {"include", "fw_sources", "flags"} - lists.keys()
    if missing:
        raise BuildError(f"{firmware}/bindings/setup.py: no {', '.join(sorted(missing))} found in it")
    return lists["include"], lists["fw_sources"], lists["flags"]


def write_interface(firmware, work, include, log):
    """SWIG's wrapper of the firmware's interface plus the app's entry points; returns its path."""
    interface = work / "py" / "cffirmware.i"
    interface.parent.mkdir(parents=True, exist_ok=True)
    interface.write_text((firmware / "bindings/cffirmware.i").read_text() + "\n" + (HERE / "quadsmc_oot.i").read_text())
    wrapper = work / "py" / "cffirmware_wrap.c"
    run(["swig", "-python", *[f"-I{d}" for d in include], "-o", wrapper, interface], log)
    return wrapper


def compile_module(firmware, work, jobs, log):
    """Compiles and links ``_cffirmware`` into ``work/py``; returns that folder."""
    include, fw_sources, flags = setup_lists(firmware)
    generated = work / "app" / "build" / "include" / "generated"
    include_dirs = [generated if d == "build/include/generated" else firmware / d for d in include]
    include_dirs += [firmware / "src/modules/interface/controller", firmware / "src/config"]
    wrapper = write_interface(firmware, work, include_dirs, log)
    objects = work / "py" / "obj"
    objects.mkdir(exist_ok=True)
    python_include = sysconfig.get_paths()["include"]
    firmware_flags = ["-c", "-fPIC", *flags, "-Werror=implicit-function-declaration", f"-I{python_include}",
                      *[f"-I{d}" for d in include_dirs]]
    # The app: its RTOS headers for the host first, then quadsmc and the app's own folder.
    app_flags = [f"-I{HERE / 'host'}", *firmware_flags, f"-I{QUADSMC_ROOT / 'include'}",
                 f"-I{QUADSMC_ROOT / 'src/c_api'}", f"-I{APP / 'src'}"]
    jobs_list = [("gcc", firmware / s, firmware_flags) for s in fw_sources] + [("gcc", wrapper, firmware_flags)]
    for source in APP_SOURCES:
        if source.suffix == ".cpp":
            jobs_list.append(("g++", source, ["-std=c++17", "-fno-exceptions", *app_flags, *EIGEN_FLAGS]))
        else:
            jobs_list.append(("gcc", source, app_flags))

    def compile_one(index_job):
        index, (compiler, source, source_flags) = index_job
        target = objects / f"{index:03d}_{pathlib.Path(source).stem}.o"
        run([compiler, *source_flags, source, "-o", target], objects / f"{target.stem}.log")
        return target

    try:
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            object_files = list(pool.map(compile_one, enumerate(jobs_list)))
    except BuildError as error:
        raise BuildError(f"compiling the bindings: {error}") from None
    module = work / "py" / ("_cffirmware" + sysconfig.get_config_var("EXT_SUFFIX"))
    run(["g++", "-shared", "-o", module, *object_files, "-lm"], log)
    return work / "py"


def build(firmware, work, jobs):
    """All three steps; returns (folder holding the cffirmware module, firmware size line)."""
    firmware = pathlib.Path(firmware).resolve()
    check_firmware(firmware)
    work.mkdir(parents=True, exist_ok=True)
    log = work / "build.log"
    log.write_text("")
    size = build_firmware(firmware, work, jobs, log)
    module_dir = compile_module(firmware, work, jobs, log)
    return module_dir, size


def load(module_dir):
    """Imports the built cffirmware from ``module_dir`` (and only from there)."""
    sys.path.insert(0, str(module_dir))
    import cffirmware  # noqa: E402 (built above)
    if os.path.dirname(os.path.abspath(cffirmware.__file__)) != str(module_dir):
        raise BuildError(f"imported {cffirmware.__file__}, not the module built in {module_dir}")
    return cffirmware
