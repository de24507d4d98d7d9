#!/usr/bin/env python3
"""Check that an HDF5 table written by bearing-tables is readable and self-describing
from Python, and that it holds the same numbers as the CSV table of the same run.

Usage: h5py_check.py TABLE.h5 TABLE.csv [--dump OUT.json]

With --dump, every dataset (axes, quantities, status) as h5py reads it is written to OUT.json
(floats as Python repr, the shortest round-trip decimals; C order), for the Rust test
`h5py_sees_the_rust_readers_values` (tests/reading.rs) to compare bit for bit with the Rust
reader, HDF5-only datasets included.

Checks:
- root attributes `config`, `tool_version`, `frame` and the layout attributes `axes`,
  `quantities`, `csv_columns` exist;
- every axis is a 1-D dimension scale named after the axis;
- every other dataset (quantities and `status`) has the shape of the axes and, for each
  dimension i, exactly one attached dimension scale, named after axis i;
- every dataset has a `units` attribute;
- every column of the CSV equals the HDF5 values flattened in C order (axes broadcast to
  one value per point): exact float equality (both files print shortest round-trip
  decimals), NaN equal to NaN; the status strings are equal;
- the CSV's last column `table_id` holds, on every row, the HDF5 root attribute `table_id`.

Prints a short summary; exits 1 with a message naming every failure.
"""

import csv
import math
import sys

import h5py
import numpy as np


def as_str(value):
    """An attribute or string-dataset element as str (h5py may give bytes)."""
    if isinstance(value, bytes):
        return value.decode("utf-8")
    if isinstance(value, np.ndarray) and value.shape == ():
        return as_str(value[()])
    return str(value)


def split_names(text):
    return text.split(",") if text else []


def same_float(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file")
    header, body = rows[0], rows[1:]
    columns = {name: [r[i] for r in body] for i, name in enumerate(header)}
    for n, r in enumerate(body, start=2):
        if len(r) != len(header):
            raise ValueError(f"{path}: line {n} has {len(r)} fields, header has {len(header)}")
    return header, columns, len(body)


def check(h5_path, csv_path):
    failures = []
    fail = failures.append

    header, csv_columns, n_rows = read_csv(csv_path)

    with h5py.File(h5_path, "r") as f:
        attrs = f.attrs
        for key in ("config", "tool_version", "frame", "axes", "quantities", "csv_columns"):
            if key not in attrs:
                fail(f"root attribute {key!r} is missing")
        axes = split_names(as_str(attrs.get("axes", "")))
        quantities = split_names(as_str(attrs.get("quantities", "")))
        columns = split_names(as_str(attrs.get("csv_columns", "")))

        # Axes: 1-D dimension scales named after themselves.
        shape = []
        for name in axes:
            if name not in f:
                fail(f"axis dataset {name!r} is missing")
                shape.append(0)
                continue
            ds = f[name]
            shape.append(ds.shape[0] if ds.ndim == 1 else 0)
            if ds.ndim != 1:
                fail(f"axis {name!r} has shape {ds.shape}, expected 1-D")
            if not h5py.h5ds.is_scale(ds.id):
                fail(f"axis {name!r} is not a dimension scale")
            elif as_str(h5py.h5ds.get_scale_name(ds.id)) != name:
                fail(f"axis {name!r} has scale name {h5py.h5ds.get_scale_name(ds.id)!r}")
        shape = tuple(shape)
        n_points = int(np.prod(shape, dtype=np.int64)) if shape else 1

        # Every dataset has units; every non-axis dataset has one scale per dimension.
        for name, ds in f.items():
            if not isinstance(ds, h5py.Dataset):
                continue
            if "units" not in ds.attrs:
                fail(f"dataset {name!r} has no 'units' attribute")
            if name in axes:
                continue
            if name not in quantities and name != "status":
                fail(f"dataset {name!r} is listed neither in 'quantities' nor is it 'status'")
            if ds.shape != shape:
                fail(f"dataset {name!r} has shape {ds.shape}, expected {shape} (axes {axes})")
                continue
            for i, axis in enumerate(axes):
                dim = ds.dims[i]
                keys = list(dim.keys())
                if len(dim) != 1 or keys != [axis]:
                    fail(
                        f"dataset {name!r} dimension {i}: attached scales {keys}, "
                        f"expected exactly [{axis!r}]"
                    )
                elif dim[0].name != "/" + axis:
                    fail(f"dataset {name!r} dimension {i}: scale is {dim[0].name}, expected /{axis}")
        for name in quantities + ["status"]:
            if name not in f:
                fail(f"dataset {name!r} is missing")

        # Values: CSV columns against flattened datasets.
        # Tables of this version end with `table_id` (the same on every row and in the
        # HDF5 root attribute); older ones end with `status`.
        table_id = as_str(attrs["table_id"]) if "table_id" in attrs else None
        expected_header = columns + ["status"] + (["table_id"] if table_id is not None else [])
        if header != expected_header:
            fail(f"CSV header {header} differs from csv_columns + status (+ table_id) {expected_header}")
        elif table_id is not None:
            ids = set(csv_columns["table_id"])
            if ids != {table_id}:
                fail(f"CSV table_id {sorted(ids)[:3]} differs from the HDF5 root attribute {table_id!r}")
        if n_rows != n_points:
            fail(f"CSV has {n_rows} rows, HDF5 has {n_points} points (shape {shape})")
        else:
            grids = np.meshgrid(*[f[a][...] for a in axes if a in f], indexing="ij")
            flat_axes = {
                a: g.ravel(order="C") for a, g in zip([a for a in axes if a in f], grids)
            }
            for name in columns:
                if name not in csv_columns:
                    continue
                if name in flat_axes:
                    values = flat_axes[name]
                elif name in f and f[name].shape == shape:
                    values = f[name][...].ravel(order="C")
                else:
                    continue
                text = csv_columns[name]
                bad = []
                for row, (t, v) in enumerate(zip(text, values)):
                    try:
                        c = float(t)
                    except ValueError:
                        bad.append(f"row {row}: CSV {t!r} is not a number")
                        continue
                    if not same_float(c, float(v)):
                        bad.append(f"row {row}: CSV {t} HDF5 {float(v)!r}")
                if bad:
                    fail(f"column {name!r}: {len(bad)} values differ, first: {bad[0]}")
            if "status" in f and f["status"].shape == shape and "status" in csv_columns:
                h5_status = [as_str(s) for s in f["status"][...].ravel(order="C")]
                diff = [
                    i for i, (a, b) in enumerate(zip(csv_columns["status"], h5_status)) if a != b
                ]
                if diff:
                    i = diff[0]
                    fail(
                        f"status: {len(diff)} rows differ, first row {i}: "
                        f"CSV {csv_columns['status'][i]!r} HDF5 {h5_status[i]!r}"
                    )
        summary = (
            f"{h5_path}: {len(axes)} axes {axes} (shape {shape}), "
            f"{len(quantities)} quantities, {n_points} points, "
            f"{sum(1 for s in csv_columns.get('status', []) if s != 'ok')} failed"
        )
    return summary, failures


def dump(h5_path, out_path):
    """Every dataset as h5py reads it: name -> list of repr strings (floats) or strings."""
    import json

    out = {}
    with h5py.File(h5_path, "r") as f:
        for name, ds in f.items():
            values = ds[...].ravel(order="C")
            if ds.dtype.kind in "fiu":
                out[name] = [repr(float(v)) for v in values]
            else:
                out[name] = [as_str(v) for v in values]
    with open(out_path, "w", encoding="utf-8") as g:
        json.dump(out, g)


def main(argv):
    dump_to = None
    if len(argv) == 5 and argv[3] == "--dump":
        dump_to = argv[4]
        argv = argv[:3]
    if len(argv) != 3:
        print(f"usage: {argv[0]} TABLE.h5 TABLE.csv [--dump OUT.json]", file=sys.stderr)
        return 2
    try:
        if dump_to:
            dump(argv[1], dump_to)
        summary, failures = check(argv[1], argv[2])
    except (OSError, ValueError, KeyError) as e:
        print(f"h5py check FAILED: {e}", file=sys.stderr)
        return 1
    print(summary)
    if failures:
        print(f"h5py check FAILED ({len(failures)} problems):", file=sys.stderr)
        for msg in failures:
            print(f"  - {msg}", file=sys.stderr)
        return 1
    print("h5py check passed: dimension scales, units, root attributes, values and status agree")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
