"""occam.load: a results folder's table, with each column's unit from its columns.json."""

import csv
import json
import os


def _typed(values):
    """A column's cells as numbers where every filled one is a number (empty cells NaN)."""
    import numpy as np

    numbers = []
    for v in values:
        if v == "":
            numbers.append(float("nan"))
            continue
        try:
            numbers.append(float(v))
        except ValueError:
            return np.array(values, dtype=object)
    return np.array(numbers)


def _unit(name, columns):
    if name in columns["columns"]:
        return columns["columns"][name]["unit"]
    for prefix, family in columns.get("families", {}).items():
        if name.startswith(prefix):
            return family["unit"]
    return ""


class Table(dict):
    """A results table without pandas: column name -> NumPy array, and `units` per column."""

    units: dict


def load(results_dir, table="results.csv"):
    """The table of a results folder (``results/<experiment>``).

    A pandas DataFrame where pandas is installed (units in ``frame.attrs["units"]``), else an
    occam.tables.Table: a dict of NumPy arrays with a ``units`` dict. Empty cells are NaN.
    """
    from ._occam import Error

    folder = os.fspath(results_dir)
    path = os.path.join(folder, table)
    schema = os.path.join(folder, "columns.json")
    for needed in (path, schema):
        if not os.path.isfile(needed):
            raise Error(f"{needed}: no such file; expected a results folder that `occam run` wrote")
    with open(schema) as f:
        columns = json.load(f)
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise Error(f"{path}: empty; expected a header and a row per point")
    header, cells = rows[0], rows[1:]
    data = {name: _typed([row[i] for row in cells]) for i, name in enumerate(header)}
    units = {name: _unit(name, columns) for name in header}
    try:
        import pandas
    except ImportError:
        out = Table(data)
        out.units = units
        return out
    frame = pandas.DataFrame(data)
    frame.attrs["units"] = units
    return frame
