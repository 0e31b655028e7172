#!/usr/bin/env python3
"""The Crazyflie app in the loop: quadsmc's app compiled into crazyflie-firmware's own Python
bindings (cffirmware) and flown through the firmware's stabilizer steps (the controller,
powerDistribution, powerDistributionCap) beside the firmware's Lee and Mellinger controllers, on
quadsmc's plant with its Crazyflie preset and, when RotorPy is installed, on RotorPy's Crazyflie.

    CRAZYFLIE_FIRMWARE=/path/to/crazyflie-firmware .venv/bin/python examples/crazyflie/in_the_loop.py

The checkout needs its submodules (``git clone --recursive``); it is only read. What is built
goes to ``--work`` (a new folder, or one this script made). Needs what the app's build needs
(arm-none-eabi GCC, Eigen), SWIG, and the quadsmc Python package (README's install line).
Without a checkout it says what to set and exits 0. See README.md beside it for the figures.
"""

import argparse
import contextlib
import ctypes
import os
import pathlib
import sys
import time

MARKER = ".quadsmc-in-the-loop"


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--firmware", default=os.environ.get("CRAZYFLIE_FIRMWARE"),
                        help="crazyflie-firmware checkout with submodules (default: $CRAZYFLIE_FIRMWARE)")
    parser.add_argument("--work", default="crazyflie-in-the-loop", type=pathlib.Path,
                        help="folder for the builds (default: ./crazyflie-in-the-loop)")
    parser.add_argument("--plants", default="all",
                        help="quadsmc, rotorpy or all (default: all installed)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel compilations")
    parser.add_argument("--no-build", action="store_true",
                        help="fly the module an earlier run built in --work")
    args = parser.parse_args(argv)
    if args.plants not in ("all", "quadsmc", "rotorpy"):
        parser.error(f"--plants: {args.plants!r} is not one of quadsmc, rotorpy, all")
    if args.jobs < 1:
        parser.error(f"--jobs: {args.jobs} must be 1 or more")
    return args


def claim_work_folder(work):
    """Makes ``work`` this script's, or refuses a folder it did not make; returns an error or None."""
    if work.exists() and not work.is_dir():
        return f"--work {work}: exists and is not a folder"
    if work.is_dir() and any(work.iterdir()) and not (work / MARKER).exists():
        return f"--work {work}: exists, is not empty and was not made by this script: give a new folder"
    work.mkdir(parents=True, exist_ok=True)
    (work / MARKER).write_text("made by examples/crazyflie/in_the_loop.py; it may replace what is here\n")
    return None


def cell(figures, key, digits=1):
    if figures.get("diverged"):
        return "diverged"
    return f"{figures[key]:.{digits}f}" if key in figures else ""


def table_rows(results):
    """Markdown rows: plant, controller, then COLUMNS (mm, and s for the step's settling)."""
    rows = ["| plant | controller | hover RMS (mm) | 2 m/s wind: RMS (mm) | max (mm) | 1 m circle RMS (mm) "
            "| 1 m step: overshoot (mm) | within 5 cm after (s) |",
            "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for (plant, controller), by_scenario in results.items():
        rows.append(f"| {plant} | {controller} | {cell(by_scenario['hover'], 'rms_mm', 2)} "
                    f"| {cell(by_scenario['wind'], 'rms_mm')} | {cell(by_scenario['wind'], 'max_mm')} "
                    f"| {cell(by_scenario['circle'], 'rms_mm')} | {cell(by_scenario['step'], 'overshoot_mm')} "
                    f"| {cell(by_scenario['step'], 'settle_s', 2)} |")
    return rows


@contextlib.contextmanager
def console_on_stderr():
    """The app's console (DEBUG_PRINT is printf in the bindings) on standard error, so that
    standard output holds the table alone."""
    libc = ctypes.CDLL(None)
    sys.stdout.flush()
    saved = os.dup(1)
    os.dup2(2, 1)
    try:
        yield
    finally:
        libc.fflush(None)
        os.dup2(saved, 1)
        os.close(saved)


def fly_all(cf, plant_classes):
    from loop import flights
    controllers = flights.Controllers(cf)
    results = {}
    for plant_class in plant_classes:
        for name in controllers.names():
            by_scenario = {}
            for scenario in flights.scenarios():
                plant = plant_class(scenario.wind)
                started = time.monotonic()
                trace = flights.fly(cf, controllers.make(name, plant.mass), plant, scenario)
                by_scenario[scenario.name] = flights.measure(scenario, *trace)
                print(f"  {plant_class.name:8} {name:10} {scenario.name:7} {by_scenario[scenario.name]} "
                      f"({time.monotonic() - started:.1f} s)", file=sys.stderr, flush=True)
            results[(plant_class.name, name)] = by_scenario
    return results


def main(argv):
    args = parse_arguments(argv)
    if not args.firmware:
        print("in_the_loop.py: no crazyflie-firmware checkout given, so nothing was built or flown. Set\n"
              "CRAZYFLIE_FIRMWARE=/path/to/crazyflie-firmware or pass --firmware PATH: a clone with its\n"
              "submodules (git clone --recursive https://github.com/bitcraze/crazyflie-firmware.git).")
        return 0
    here = pathlib.Path(__file__).resolve().parent
    sys.path.insert(0, str(here))
    from loop import bindings, plants
    firmware = pathlib.Path(args.firmware).resolve()
    work = args.work.resolve()
    try:
        bindings.check_firmware(firmware)
    except bindings.BuildError as error:
        print(f"in_the_loop.py: --firmware {error}", file=sys.stderr)
        return 2
    refused = claim_work_folder(work)
    if refused:
        print(f"in_the_loop.py: {refused}", file=sys.stderr)
        return 2
    plant_classes = plants.available_plants()
    if args.plants != "all":
        plant_classes = [p for p in plant_classes if p.name.lower() == args.plants]
        if not plant_classes:
            print(f"in_the_loop.py: --plants {args.plants}: not installed (pip install rotorpy)", file=sys.stderr)
            return 2
    size = ""
    try:
        if args.no_build:
            module_dir = work / "py"
        else:
            print(f"building in {work} (the firmware with the app, then its Python bindings)", file=sys.stderr)
            module_dir, size = bindings.build(firmware, work, args.jobs)
        cf = bindings.load(module_dir)
    except (bindings.BuildError, ImportError) as error:
        print(f"in_the_loop.py: {error}", file=sys.stderr)
        return 2
    print(f"crazyflie-firmware {bindings.firmware_commit(firmware)} (cf2), the app and the firmware's controllers "
          "through powerDistribution and powerDistributionCap at 1 kHz")
    if size:
        print(f"the firmware with the app: {size.strip()}")
    if len(plant_classes) == 1 and args.plants == "all":
        print("RotorPy is not installed: quadsmc's plant only (pip install rotorpy==3.0.0 for both)")
    with console_on_stderr():
        results = fly_all(cf, plant_classes)
    print("\n".join(table_rows(results)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
