"""Files written so that a reader never sees half of one: each goes to a
temporary name in the target directory and is renamed over the target
(os.replace is atomic on one file system), so an interrupted run leaves the
previous file intact. Every file is readable by all (0644).

CSVs follow the layout of fmpy.util.write_csv (quoted column names, time
first, one row per sample) with Booleans written as 0/1, so that fmpy's own
read_csv can load them too.
"""

import contextlib
import os
import tempfile

import numpy as np


@contextlib.contextmanager
def atomic_path(path, suffix=""):
    """Yield a temporary path beside `path`; rename it over `path` when the
    block succeeds, remove it when the block fails."""
    path = os.fspath(path)
    directory = os.path.dirname(path) or "."
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=suffix + ".tmp",
                               dir=directory)
    os.close(fd)
    try:
        yield tmp
        os.chmod(tmp, 0o644)  # mkstemp makes it 0600: the results are for everyone to read
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.remove(tmp)
        raise


def write_text(path, text):
    with atomic_path(path) as tmp:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)


def _column_literals(column):
    column = np.asarray(column)
    if column.dtype == np.bool_:
        return ["1" if v else "0" for v in column.tolist()]
    if np.issubdtype(column.dtype, np.integer):
        return [str(v) for v in column.tolist()]
    return [repr(v) for v in column.astype(np.float64).tolist()]  # shortest text that reads back exactly


def format_csv(series):
    """CSV text of a structured array (or a dict of equal-length arrays) whose
    first column is time."""
    names = list(series.dtype.names) if hasattr(series, "dtype") else list(series)
    if names[0] != "time":
        raise ValueError(f"the first column must be 'time', got '{names[0]}'")
    columns = [_column_literals(series[n]) for n in names]
    lines = [",".join(f'"{n}"' for n in names)]
    lines.extend(",".join(row) for row in zip(*columns))
    return "\n".join(lines) + "\n"


def write_csv(path, series):
    write_text(path, format_csv(series))


def read_csv(path):
    """Structured float64 array from a CSV written by write_csv (or fmpy's)."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().rstrip("\n").split(",")
        names = [h.strip().strip('"') for h in header]
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    data = np.empty(len(rows), dtype=[(n, np.float64) for n in names])
    for j, name in enumerate(names):
        data[name] = [_parse(row[j]) for row in rows]
    return data


def _parse(literal):
    literal = literal.strip()
    if literal in ("True", "False"):  # fmpy's own write_csv prints Booleans so
        return 1.0 if literal == "True" else 0.0
    return float(literal)
