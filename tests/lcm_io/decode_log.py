"""Decodes a naowalk LCM log with LCM's Python reader (lcm.EventLog) and the generated Python
package (build/python/naowalk). Usage: decode_log.py LOG CYCLES. Exits 1 naming the first problem."""
import sys

import lcm
import naowalk

CHANNEL_TYPES = {
    "NAOWALK_PARAMS": naowalk.walk_params_t,
    "NAOWALK_STATE": naowalk.walk_state_t,
    "NAOWALK_STABILITY": naowalk.stability_t,
    "NAOWALK_TIMING": naowalk.controller_timing_t,
    "NAOWALK_TRUTH": naowalk.sim_truth_t,
}
JOINTS = [side + joint for side in "LR" for joint in
          ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")]
CYCLE_US = 20000


def fail(message):
    print("decode_log.py: " + message, file=sys.stderr)
    sys.exit(1)


def main(path, cycles):
    decoded = {channel: [] for channel in CHANNEL_TYPES}
    for event in lcm.EventLog(path, "r"):
        if event.channel not in CHANNEL_TYPES:
            fail("unexpected channel %s" % event.channel)
        msg = CHANNEL_TYPES[event.channel].decode(event.data)
        if msg.encode() != event.data:
            fail("%s at %d does not re-encode to the logged bytes" % (event.channel, event.timestamp))
        if msg.utime != event.timestamp:
            fail("%s: utime %d != event timestamp %d" % (event.channel, msg.utime, event.timestamp))
        decoded[event.channel].append(msg)

    counts = {channel: len(msgs) for channel, msgs in decoded.items()}
    want = {channel: cycles for channel in CHANNEL_TYPES}
    want["NAOWALK_PARAMS"] = 1
    if counts != want:
        fail("counts %s, expected %s" % (counts, want))
    for channel in ("NAOWALK_STATE", "NAOWALK_STABILITY", "NAOWALK_TIMING", "NAOWALK_TRUTH"):
        utimes = [msg.utime for msg in decoded[channel]]
        if utimes != [k * CYCLE_US for k in range(cycles)]:
            fail("%s utimes are not 50 Hz from 0: %s" % (channel, utimes[:5]))
    for state in decoded["NAOWALK_STATE"]:
        if state.num_joints != 12 or list(state.joint_names) != JOINTS:
            fail("joint names %s" % state.joint_names)
        if len(state.q_measured) != 12 or len(state.q_W_torso) != 4:
            fail("array sizes of walk_state_t")
    for stability in decoded["NAOWALK_STABILITY"]:
        if len(stability.aos_S) != stability.num_aos_points or len(stability.fsr) != 8:
            fail("array sizes of stability_t")
    params = decoded["NAOWALK_PARAMS"][0]
    if params.urdf != "urdf/nao.urdf" or params.ik_method != "lm":
        fail("walk_params_t strings: %r %r" % (params.urdf, params.ik_method))
    print("decode_log.py: %s decoded, %s" % (path, counts))


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
