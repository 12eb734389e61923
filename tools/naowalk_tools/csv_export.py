"""CSV export of a decoded log: one file per channel, one row per message, one column per LCM
field. Arrays are flattened with index suffixes (q_measured_0 .. q_measured_11, fsr_S_0_0 ..
fsr_S_7_2); a variable-size array gets as many columns as its largest instance in the log, and
shorter instances leave the rest of their cells empty. Booleans are written as 0/1, floats with
full precision (Python's shortest round-trip form)."""
import csv
import itertools
import os

import numpy as np


def _max_shapes(channel):
    """Field -> largest shape of that field over the channel's messages (() for scalars)."""
    shapes = {}
    for field in channel.fields:
        shape = ()
        for value in channel.column(field):
            this = np.shape(value)
            # An empty variable array has shape (0,): pad the shorter shape with zeros.
            rank = max(len(shape), len(this))
            shape = tuple(max(a, b) for a, b in zip(shape + (0,) * (rank - len(shape)),
                                                     this + (0,) * (rank - len(this))))
        shapes[field] = shape
    return shapes


def _cell(value):
    if isinstance(value, bool):
        return int(value)
    return value


def _element(value, index):
    """value[i][j]... for index (i, j, ...), or None where the message's array is shorter."""
    for i in index:
        if i >= len(value):
            return None
        value = value[i]
    return value


def columns(channel):
    """The CSV header of the channel: (column names, [(field, index tuple)]) in field order."""
    names, keys = [], []
    for field, shape in _max_shapes(channel).items():
        if not shape:
            names.append(field)
            keys.append((field, ()))
            continue
        for index in itertools.product(*(range(n) for n in shape)):
            names.append(field + "".join("_%d" % i for i in index))
            keys.append((field, index))
    return names, keys


def write_channel_csv(channel, path):
    """Writes the channel's messages to path as CSV; returns the number of rows written."""
    names, keys = columns(channel)
    with open(path, "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(names)
        for message in channel.messages:
            row = []
            for field, index in keys:
                value = getattr(message, field)
                value = _element(value, index) if index else value
                row.append("" if value is None else _cell(value))
            writer.writerow(row)
    return len(channel.messages)


def write_log_csv(log, out_dir):
    """Writes out_dir/<CHANNEL>.csv for every naowalk channel of the log; returns the paths."""
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for name, channel in log.channels.items():
        path = os.path.join(out_dir, name + ".csv")
        write_channel_csv(channel, path)
        paths.append(path)
    return paths
