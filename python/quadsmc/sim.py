"""quad_sim from Python: one flight, a batch, or a campaign shard, as numpy arrays.

Options are quad_sim's (``quad_sim --help``), as keyword arguments with ``_`` for ``-``::

    flight = quadsmc.sim.fly(traj="circle", vehicle="crazyflie", design_gains=True, rate=100)
    flight["x"], flight.columns, flight.provenance["vehicle.mass"]

A parameter file is ``config="file.toml"``; ``params={"vehicle": {"mass": 0.03}}`` gives the same keys
as a dict. Vectors are sequences, flags ``True``. The result's ``csv`` is the same bytes quad_sim
writes for the equivalent command, which the provenance records. Batches and campaigns fly on
every core with the GIL released; Ctrl-C stops them (KeyboardInterrupt).
"""

import math
import os
import tempfile

import numpy as np

from . import _core

__all__ = ["Flight", "Table", "fly", "batch", "campaign", "command_line"]


def _value_text(name, value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, np.integer, np.floating)):
        return repr(float(value)) if isinstance(value, (float, np.floating)) and not float(value).is_integer() \
            else str(value)
    if isinstance(value, str):
        return value
    try:
        return ",".join(_value_text(name, v) for v in value)
    except TypeError:
        raise TypeError(f"{name}: expected a number, a string, a bool or a sequence, got {type(value).__name__}") \
            from None


def command_line(config=None, **options):
    """quad_sim's arguments for these options (what the provenance records)."""
    args = []
    if config is not None:
        args += ["--config", os.fspath(config)]
    for name, value in options.items():
        if value is None:
            continue
        flag = "--" + name.replace("_", "-")
        if value is True:
            args.append(flag)
        elif value is False:
            args.append(flag + "=false")
        else:
            args += [flag, _value_text(name, value)]
    return args


def _toml_value(key, value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        if not math.isfinite(value):
            raise ValueError(f"params: {key}: {value} is not a finite number")
        return repr(float(value))
    try:
        return "[" + ", ".join(_toml_value(key, v) for v in value) + "]"
    except TypeError:
        raise TypeError(f"params: {key}: expected a number, a string, a bool or a sequence") from None


def _params_file(params, directory):
    if not isinstance(params, dict):
        raise TypeError("params: expected a dict of tables, {'vehicle': {'mass': 0.03}, ...}")
    lines = []
    for section, table in params.items():
        if not isinstance(table, dict):
            raise TypeError(f"params: '{section}' must be a dict of keys (a parameter file's [{section}] table)")
        lines.append(f"[{section}]")
        lines += [f"{key} = {_toml_value(section + '.' + key, value)}" for key, value in table.items()]
    path = os.path.join(directory, "params.toml")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return path


def _args(config, params, options, directory):
    if config is not None and params is not None:
        raise ValueError("give config (a parameter file) or params (a dict), not both")
    if params is not None:
        config = _params_file(params, directory)
    return command_line(config, **options)


def _provenance(lines):
    provenance, section = {}, ""
    for line in lines:
        text = line[1:].strip()
        if text.startswith("[") and text.endswith("]"):
            section = text[1:-1]
        elif " = " in text:
            key, value = text.split(" = ", 1)
            provenance[(section + "." if section else "") + key.strip()] = value.strip().strip('"')
        elif ": " in text:
            key, value = text.split(": ", 1)
            provenance.setdefault(key.strip(), value.strip())
    return provenance


class Table:
    """A quad_sim CSV as named numpy columns: ``table["x"]``, ``table.columns``, ``table.data``."""

    def __init__(self, csv):
        self.csv = bytes(csv)
        text = self.csv.decode("utf-8")
        lines = text.splitlines()
        header = [ln for ln in lines if ln.startswith("#")]
        rows = [ln for ln in lines if ln and not ln.startswith("#")]
        self.columns = rows[0].split(",") if rows else []
        self.provenance = _provenance(header[:-1] if header else [])
        self.last_line = header[-1] if header else ""
        self.complete = self.last_line.startswith("# complete:")
        body = rows[1:]
        if body:
            cells = [r.split(",") for r in body]
            self.text = {name: [c[i] for c in cells] for i, name in enumerate(self.columns)}
            numeric = {}
            for name, values in self.text.items():
                try:
                    numeric[name] = np.array([float(v) for v in values])
                except ValueError:
                    numeric[name] = np.array(values)
            self._columns = numeric
        else:
            self.text = {name: [] for name in self.columns}
            self._columns = {name: np.zeros(0) for name in self.columns}

    @property
    def data(self):
        """The numeric columns as one 2-D float64 array, rows by columns."""
        numeric = [self._columns[c] for c in self.columns if self._columns[c].dtype.kind == "f"]
        return np.column_stack(numeric) if numeric else np.zeros((0, 0))

    def __getitem__(self, column):
        try:
            return self._columns[column]
        except KeyError:
            raise KeyError(f"no column '{column}' (columns: {', '.join(self.columns)})") from None

    def __len__(self):
        return len(next(iter(self._columns.values()))) if self._columns else 0

    def save(self, path, overwrite=False):
        """Writes the CSV as quad_sim would; an existing file is replaced only with overwrite=True."""
        mode = "wb" if overwrite else "xb"
        with open(path, mode) as f:
            f.write(self.csv)


class Flight(Table):
    """One flight: the trajectory's columns, its provenance, and quad_sim's summary."""

    def __init__(self, result):
        super().__init__(result["csv"])
        self.summary = dict(result["summary"])
        self.diverged = bool(result["diverged"])
        self.failure = result["failure"] if self.diverged else None
        self.failure_time = result["failure_time"] if self.diverged else None


def _progress_callback(progress, description):
    if progress is None or progress is False:
        return None
    if callable(progress):
        return progress
    try:
        from tqdm import tqdm
    except ImportError:  # no tqdm: a line on standard error
        import sys

        def show(done, total):
            sys.stderr.write(f"\r  {description}: {done} / {total} flights")
            if done == total:
                sys.stderr.write("\n")
        return show
    bar = {}

    def update(done, total):
        if "bar" not in bar:
            bar["bar"] = tqdm(total=total, desc=description, unit="flight")
        bar["bar"].update(done - bar["bar"].n)
        if done == total:
            bar["bar"].close()
    return update


def fly(config=None, params=None, **options):
    """Flies one quad_sim scenario; returns a :class:`Flight`. Invalid options raise ValueError."""
    with tempfile.TemporaryDirectory() as directory:
        return Flight(_core._fly(_args(config, params, options, directory)))


def batch(flights, config=None, params=None, progress=None, **options):
    """Flies ``flights`` seeded Monte-Carlo flights of a scenario (quad_sim ``--batch``) in lanes on every
    core; returns a :class:`Table` of one row per flight (its ``flight_steps``, ``seconds`` and
    ``engine`` too). ``progress``: True for a bar (tqdm where installed), or a callable(done, total)."""
    with tempfile.TemporaryDirectory() as directory:
        result = _core._batch(_args(config, params, dict(options, batch=int(flights)), directory),
                              _progress_callback(progress, "batch"))
    table = Table(result["csv"])
    table.flight_steps, table.seconds, table.engine = result["flight_steps"], result["seconds"], result["engine"]
    return table


def campaign(file, shard=0, shards=1, threads=0, engine="auto", progress=None):
    """Flies shard ``shard`` of ``shards`` of a campaign file (``quad_sim campaign FILE --shard I/K``);
    returns a :class:`Table` of its rows, the same bytes as the shard's file."""
    return Table(_core._campaign(os.fspath(file), int(shard), int(shards), int(threads), engine,
                                 _progress_callback(progress, "campaign"))["csv"])
