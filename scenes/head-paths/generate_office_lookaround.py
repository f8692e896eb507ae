#!/usr/bin/env python3
"""Writes office_lookaround.csv: a scripted head path in gazelight's trace format (docs/tracking.md).

A viewer stands 20 m in front of an office building (the demo puts the facade in the plane z = 0,
facing +z; the viewer's eyes start at (0, 1.70, 20) m looking along -z), looks left along the facade,
right, up to the roofline, along it, glances down-left and comes back: 10 s at 100 Hz. Head angles
move between keyframes with a cosine ease (peak rates 55-85 deg/s, like a relaxed look around); the
eyes sit 10 cm above and 8 cm in front of the neck pivot, so turning the head also moves them, and
the body sways a few centimetres.

Run: python3 scenes/head-paths/generate_office_lookaround.py > scenes/head-paths/office_lookaround.csv
"""
import math

RATE_HZ = 100
DURATION_S = 10.0
NECK = (0.0, 1.60, 20.08)            # neck pivot, metres
EYES_FROM_NECK = (0.0, 0.10, -0.08)  # eye midpoint relative to the pivot, in head axes
# (time s, azimuth deg, elevation deg): azimuth > 0 turns right, elevation > 0 looks up.
KEYFRAMES = [
    (0.0, 0.0, 5.0), (0.8, 0.0, 5.0), (2.0, -35.0, 8.0), (2.6, -35.0, 8.0), (4.0, 30.0, 12.0),
    (4.6, 30.0, 12.0), (5.6, 8.0, 38.0), (7.0, 12.0, 40.0), (7.6, -15.0, 22.0), (8.8, -15.0, 22.0),
    (10.0, 0.0, 5.0),
]


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def axis_angle(axis, degrees):
    h = math.radians(degrees) / 2.0
    s = math.sin(h)
    return (math.cos(h), axis[0] * s, axis[1] * s, axis[2] * s)


def rotate(q, v):
    w, x, y, z = qmul(qmul(q, (0.0, *v)), (q[0], -q[1], -q[2], -q[3]))
    return (x, y, z)


def head_angles(t, keyframes=KEYFRAMES):
    for (t0, a0, e0), (t1, a1, e1) in zip(keyframes, keyframes[1:]):
        if t0 <= t <= t1:
            u = 0.5 - 0.5 * math.cos(math.pi * (t - t0) / (t1 - t0))
            return a0 + (a1 - a0) * u, e0 + (e1 - e0) * u
    return keyframes[-1][1], keyframes[-1][2]


def main():
    print("# gazelight head trace: office_lookaround (scripted; see generate_office_lookaround.py).")
    print("# Viewer 20 m in front of an office building, looking around and up; 10 s at 100 Hz.")
    print("t,x,y,z,qw,qx,qy,qz")
    for i in range(int(DURATION_S * RATE_HZ) + 1):
        t = i / RATE_HZ
        azimuth, elevation = head_angles(t)
        roll = 2.0 * math.sin(2.0 * math.pi * 0.2 * t)
        # Same convention as hmd::tracking::orientation_from_euler: Ry(-azimuth) Rx(elevation) Rz(-roll).
        q = qmul(qmul(axis_angle((0, 1, 0), -azimuth), axis_angle((1, 0, 0), elevation)), axis_angle((0, 0, 1), -roll))
        eyes = rotate(q, EYES_FROM_NECK)
        sway = (0.03 * math.sin(2 * math.pi * 0.25 * t), 0.01 * math.sin(2 * math.pi * 0.5 * t),
                0.02 * math.sin(2 * math.pi * 0.17 * t))
        p = [NECK[k] + eyes[k] + sway[k] for k in range(3)]
        print(f"{t:.2f},{p[0]:.6f},{p[1]:.6f},{p[2]:.6f},{q[0]:.7f},{q[1]:.7f},{q[2]:.7f},{q[3]:.7f}")


if __name__ == "__main__":
    main()
