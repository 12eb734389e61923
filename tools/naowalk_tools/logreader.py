"""Reads a naowalk LCM log (lcm.EventLog + the generated Python types in build/python/naowalk)
into per-channel message lists and numpy arrays.

The file is checked as a whole: every byte must belong to a complete LCM event, so a log cut off
in the middle of an event (or with garbage inside) is reported instead of silently read short.
"""
import os
import struct

import lcm
import naowalk
import numpy as np

from .errors import ToolError

# Channel name -> generated LCM type of its messages.
CHANNEL_TYPES = {
    "NAOWALK_PARAMS": naowalk.walk_params_t,
    "NAOWALK_STATE": naowalk.walk_state_t,
    "NAOWALK_STABILITY": naowalk.stability_t,
    "NAOWALK_TIMING": naowalk.controller_timing_t,
    "NAOWALK_TRUTH": naowalk.sim_truth_t,
    "NAOWALK_BALANCE": naowalk.balance_state_t,
}

# LCM log event: sync word, event number (int64), timestamp (int64), channel length (int32),
# data length (int32), then the channel name and the data.
_EVENT_HEADER_BYTES = 4 + 8 + 8 + 4 + 4
_SYNC = struct.pack(">I", 0xEDA1DA01)


class Channel:
    """The decoded messages of one channel, in log order, with numpy views of their fields."""

    def __init__(self, name, lcm_type, messages):
        self.name = name
        self.lcm_type = lcm_type
        self.messages = messages

    def __len__(self):
        return len(self.messages)

    @property
    def fields(self):
        """Field names of the LCM type, in declaration order."""
        return list(self.lcm_type.__slots__)

    @property
    def utime(self):
        """int64 array of the messages' utime (us of simulated time)."""
        return np.array([m.utime for m in self.messages], dtype=np.int64)

    @property
    def t(self):
        """float array of simulated time in s (utime / 1e6)."""
        return self.utime.astype(float) * 1e-6

    def array(self, field):
        """The field of every message stacked into one array: shape (N,) for a scalar,
        (N, d0[, d1]) for a fixed-size array. Strings give an object array. Variable-size arrays
        whose size changes between messages cannot be stacked: use column()."""
        values = self.column(field)
        if not values:
            return np.zeros((0,))
        if isinstance(values[0], str):
            return np.array(values, dtype=object)
        if isinstance(values[0], (list, tuple)):
            shapes = {np.shape(v) for v in values}
            if len(shapes) != 1:
                raise ValueError("%s.%s has sizes %s: use column()" % (self.name, field, sorted(shapes)))
        return np.asarray(values)

    def column(self, field):
        """The field of every message as a list (no stacking), e.g. the AoS polygons."""
        if field not in self.lcm_type.__slots__:
            raise KeyError("%s has no field %s (fields: %s)" % (self.name, field, ", ".join(self.fields)))
        return [getattr(m, field) for m in self.messages]


class WalkLog:
    """A decoded naowalk log: channels by name (every known channel, possibly empty), plus
    the names and event counts of channels that are not naowalk's."""

    def __init__(self, path, channels, other_channels):
        self.path = path
        self.channels = channels
        self.other_channels = other_channels

    @property
    def params(self):
        """The walk_params_t of the run, or None if the log has none."""
        messages = self.channels["NAOWALK_PARAMS"].messages
        return messages[0] if messages else None

    @property
    def state(self):
        return self.channels["NAOWALK_STATE"]

    @property
    def stability(self):
        return self.channels["NAOWALK_STABILITY"]

    @property
    def timing(self):
        return self.channels["NAOWALK_TIMING"]

    @property
    def truth(self):
        """The simulation's ground truth per cycle (empty in logs written before it existed)."""
        return self.channels["NAOWALK_TRUTH"]

    @property
    def balance(self):
        """The balance walk's model, estimates and feedback per cycle (empty for the paper's walk)."""
        return self.channels["NAOWALK_BALANCE"]

    def counts(self):
        """Channel name -> number of messages (naowalk channels only)."""
        return {name: len(channel) for name, channel in self.channels.items()}


def _check_structure(path, size, events):
    """Raises ToolError unless the events read cover the whole file, byte for byte."""
    covered = sum(_EVENT_HEADER_BYTES + len(e.channel.encode("utf-8")) + len(e.data) for e in events)
    if covered == size:
        return
    with open(path, "rb") as stream:
        head = stream.read(4)
    if not events and head != _SYNC:
        raise ToolError("%s is not an LCM log (it does not start with an LCM event)" % path)
    if covered < size:
        raise ToolError("%s is truncated or damaged: %d complete LCM events cover %d of its %d bytes"
                        % (path, len(events), covered, size))
    raise ToolError("%s is damaged: its events claim %d bytes, the file has %d" % (path, covered, size))


def read_log(path):
    """Reads and decodes the naowalk log at path. Raises ToolError (one line) if the file is
    missing, empty, not an LCM log, truncated, or holds a message that does not decode."""
    if not os.path.isfile(path):
        raise ToolError("log file %s does not exist" % path)
    size = os.path.getsize(path)
    if size == 0:
        raise ToolError("%s is empty, not an LCM log" % path)
    try:
        events = list(lcm.EventLog(path, "r"))
    except (IOError, OSError, ValueError) as error:
        raise ToolError("%s cannot be read as an LCM log: %s" % (path, error)) from None
    _check_structure(path, size, events)

    messages = {name: [] for name in CHANNEL_TYPES}
    other = {}
    for index, event in enumerate(events):
        lcm_type = CHANNEL_TYPES.get(event.channel)
        if lcm_type is None:
            other[event.channel] = other.get(event.channel, 0) + 1
            continue
        try:
            messages[event.channel].append(lcm_type.decode(event.data))
        except (ValueError, struct.error, UnicodeDecodeError):
            raise ToolError("%s: event %d on %s does not decode as naowalk.%s (a log of other LCM types?)"
                            % (path, index, event.channel, lcm_type.__name__)) from None
    if not any(messages.values()):
        raise ToolError("%s is an LCM log without naowalk channels (has: %s)"
                        % (path, ", ".join(sorted(other)) or "nothing"))
    channels = {name: Channel(name, CHANNEL_TYPES[name], msgs) for name, msgs in messages.items()}
    return WalkLog(path, channels, other)
