#!/usr/bin/env python3
"""Writes the generated seed inputs of fuzz/corpus/ (binary records, reports, frames, small files).

The text seeds (scenes, profiles, traces, requests, specs) are written here too, from the shipped
files where they are small. Run from the repository root; rewriting the seeds changes nothing else.
"""
import os
import random
import shutil
import struct
import zlib

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
rng = random.Random(1)


def put(target, name, data):
    os.makedirs(os.path.join(root, target), exist_ok=True)
    with open(os.path.join(root, target, name), "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def copy(target, name, source):
    os.makedirs(os.path.join(root, target), exist_ok=True)
    shutil.copyfile(source, os.path.join(root, target, name))


# --- scene_json: the shipped scenes and small hand-written ones (paths resolve in scenes/).
for scene in ("demo.json", "helicopter.json", "lit-demo.json", "tv-room.json"):
    copy("scene_json", scene, os.path.join("scenes", scene))
put("scene_json", "small.json", """{"camera": {"position": [0, 1, 4], "look_at": [0, 0, 0], "fov_y": 45},
 "objects": [{"mesh": "models/gem.obj", "color": [1, 0.5, 0.2, 1]},
             {"primitive": "cube", "size": 1, "texture": "textures/checker.png"}]}""")
put("scene_json", "broken.json", """{"camera": {"position": [0, 1]}, "objects": [{"primitive": "sphere",""")
put("scene_json", "empty-object.json", "{}")

# --- obj_mtl: the shipped meshes, the lantern with its MTL text after the separator.
copy("obj_mtl", "gem.obj", "scenes/models/gem.obj")
with open("scenes/models/lantern.obj") as f:
    lantern = f.read().replace("mtllib lantern.mtl", "mtllib fuzz.mtl")
with open("scenes/models/lantern.mtl") as f:
    lantern_mtl = f.read()
put("obj_mtl", "lantern.obj", lantern + "\n#%mtl\n" + lantern_mtl)
put("obj_mtl", "quad-vt-vn.obj", """v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1
vn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\nf -4//1 -3//1 -2//1\n""")
put("obj_mtl", "colors-two-materials.obj", """mtllib fuzz.mtl\nv 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1
v 1 1 0 1 1 1\nusemtl red\nf 1 2 3\nusemtl glass\nf 2 4 3\n#%mtl\nnewmtl red\nKd 1 0 0\nKa 0.1 0 0\nNs 200
newmtl glass\nKd 0.5 0.5 1\nd 0.4\nTr 0.6\nKs 1 1 1\nKe 0 0 0.1\nmap_Kd ../textures/checker.png\n""")
put("obj_mtl", "bad-index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n")

# --- image_decode: the two smallest shipped textures and tiny files of every format.
copy("image_decode", "checker.png", "scenes/textures/checker.png")
copy("image_decode", "crate.png", "scenes/textures/crate.png")


def png(width, height, color_type, bit_depth, rows):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")


put("image_decode", "gray-4x4.png", png(4, 4, 0, 8, b"".join(b"\0" + bytes(range(i, i + 4)) for i in range(4))))
put("image_decode", "rgba-2x2.png", png(2, 2, 6, 8, b"\0" + bytes(8) + b"\x01" + bytes(range(8))))
put("image_decode", "palette-missing-plte.png", png(2, 2, 3, 8, b"\0\0\0\0\0\0"))
put("image_decode", "huge-header.png", png(100000, 100000, 2, 8, b""))
bmp_pixels = bytes([0, 0, 255, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0])
put("image_decode", "2x2.bmp", b"BM" + struct.pack("<IHHI", 54 + 16, 0, 0, 54) +
    struct.pack("<IiiHHIIiiII", 40, 2, 2, 1, 24, 0, 16, 2835, 2835, 0, 0) + bmp_pixels)
put("image_decode", "2x2.tga", struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, 2, 2, 24, 0) + bytes(range(12)))
# A baseline JPEG: 8x8 grey, one DC-only block (a minimal hand-assembled file).
jpeg = bytes.fromhex(
    "ffd8ffdb004300" + "01" * 64 +
    "ffc0000b080008000801011100"
    "ffc4001f0000010501010101010100000000000000000102030405060708090a0b"
    "ffc400b5100002010303020403050504040000017d01020300041105122131410613516107227114328191a1082342b1c11552d1f02433627282090a161718191a25262728292a3435363738393a434445464748494a535455565758595a636465666768696a737475767778797a838485868788898a92939495969798999aa2a3a4a5a6a7a8a9aab2b3b4b5b6b7b8b9bac2c3c4c5c6c7c8c9cad2d3d4d5d6d7d8d9dae1e2e3e4e5e6e7e8e9eaf1f2f3f4f5f6f7f8f9fa"
    "ffda0008010100003f00" "d2cf20" "ffd9")
put("image_decode", "grey-8x8.jpg", jpeg)

# --- video_mjpeg: the stream size ((n + 1) × 8: 8x8 → 0, 0), then the frame; truncated, padded.
put("video_mjpeg", "grey-8x8", b"\x00\x00" + jpeg)
put("video_mjpeg", "padded", b"\x00\x00" + jpeg + bytes(16))
put("video_mjpeg", "truncated", b"\x00\x00" + jpeg[: len(jpeg) // 2])
put("video_mjpeg", "wrong-size", b"\x01\x01" + jpeg)

# --- video_yuyv: format, width, height, padding, step, then pixels.
for fmt, name in enumerate(("yuyv", "rgb24", "bgr24", "bgrx32")):
    put("video_yuyv", name, bytes([fmt, 15, 7, 3, 0]) + bytes(rng.randrange(256) for _ in range(16 * 8 * 4)))
put("video_yuyv", "yuyv-extremes", bytes([0, 3, 1, 0, 1]) + bytes([0, 0, 255, 255, 255, 255, 0, 0]))

# --- hmd_profile.
put("hmd_profile", "lab.json", """{"name": "lab", "eye_width": 800, "eye_height": 600, "fov_diagonal_deg": 40,
 "stereo": "frame-sequential", "modeline": "73.25 800 848 880 960 600 603 607 636 +hsync -vsync", "ipd_mm": 61}""")
put("hmd_profile", "wide.json", """{"name": "wide", "eye_width": 1024, "eye_height": 768, "fov_horizontal_deg": 70,
 "fov_vertical_deg": 55, "stereo": "mono", "refresh_hz": 75}""")
put("hmd_profile", "sbs.json", """{"name": "sbs", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60,
 "stereo": "side-by-side", "refresh_hz": 60}""")
put("hmd_profile", "bad-width.json", """{"name": "x", "eye_width": 640.5, "eye_height": 480, "fov_diagonal_deg": 60,
 "stereo": "mono"}""")

# --- trace: the first lines of the shipped head path, and JSON lines.
with open("scenes/head-paths/office_lookaround.csv") as f:
    put("trace", "office-head.csv", "".join(f.readlines()[:20]))
put("trace", "sensors.csv", "t,x,y,z,qw,qx,qy,qz,sensor,faults\n0,0,0,0,1,0,0,0,0,0\n0,1,0,0,1,0,0,0,1,0\n"
    "0.5,0,1,0,0.7071068,0.7071068,0,0,0,2\n")
put("trace", "lines.jsonl", '{"t": 0.0, "position": [0, 0, 0], "euler_deg": [0, 0, 0], "quaternion": [1, 0, 0, 0], '
    '"faults": 0}\n{"t": 0.01, "position": [0, 0.1, 0], "quaternion": [0.9990482, 0.0436194, 0, 0], "faults": 1, '
    '"sensor": 0}\n')
put("trace", "truncated.jsonl", '{"t": 0.0, "position": [0, 0, 0], "quaternion": [1, 0, 0, 0], "faults": 0}\n'
    '{"t": 0.01, "position": [0, 0')
put("trace", "backwards.csv", "t,x,y,z,qw,qx,qy,qz\n1,0,0,0,1,0,0,0\n0.5,0,0,0,1,0,0,0\n")

# --- bird_records: control byte (format | group | range), then a stream of records.
words = {0: 3, 1: 3, 2: 9, 3: 4, 4: 6, 5: 12, 6: 7}


def bird_record(word_count, values, address=None):
    out = bytearray()
    for i in range(word_count):
        v = values[i] & 0xFFFF
        lsb = (v >> 1) & 0x7F  # the low seven bits of the word's top 15, as the bird shifts them
        msb = (v >> 8) & 0x7F
        out += bytes([lsb | (0x80 if i == 0 else 0), msb])
    if address is not None:
        out.append(address)
    return bytes(out)


for fmt, count in words.items():
    stream = b"".join(bird_record(count, [rng.randrange(-16000, 16000) for _ in range(count)]) for _ in range(3))
    put("bird_records", f"format-{fmt}", bytes([fmt]) + stream)
    grouped = b"".join(bird_record(count, [0] * count, address=a) for a in (1, 2))
    put("bird_records", f"format-{fmt}-group", bytes([fmt | 0x08 | 0x10]) + grouped)
identity_quat = bird_record(7, [0, 0, 0, 32767, 0, 0, 0])
put("bird_records", "resync", bytes([6]) + b"\x01\x02" + identity_quat[:5] + identity_quat + b"\x7f" + identity_quat)

# --- usb_gazelight_report: step byte, then 24-byte reports (id 0x47, flags, sequence, time, Q14, mm).
def gazelight_report(seq, quat, pos, flags=1, sensor=0):
    return struct.pack("<BBHI4h3hBB", 0x47, flags, seq, seq * 1000,
                       *[int(q * 16384) for q in quat], *pos, sensor, 0)


reports = b"".join(gazelight_report(s, (1, 0, 0, 0), (10, 20, 30)) for s in range(3))
put("usb_gazelight_report", "three", b"\x08" + reports)
put("usb_gazelight_report", "rotated-fault", b"\x00" + gazelight_report(65535, (0.7071, 0.7071, 0, 0), (0, 0, 0), 3, 15))
put("usb_gazelight_report", "short", b"\x08" + reports[:30])

# --- usb_wrap920_report: step byte, then 26-byte reports (2 skipped bytes, twelve int16 LE).
def wrap_report(mag, accel, gyro, gyro_low):
    return b"\0\0" + struct.pack("<12h", *mag, *accel, *gyro, *gyro_low)


still = wrap_report((200, 0, 300), (0, 0, 256), (0, 0, 0), (0, 0, 0))
turning = wrap_report((180, 40, 300), (10, 5, 250), (100, -50, 2000), (90, -40, 1900))
put("usb_wrap920_report", "still", b"\x0a" + still * 4)
put("usb_wrap920_report", "turning", b"\x0a" + still + turning * 3)
put("usb_wrap920_report", "zeros", b"\x0a" + bytes(26))

# --- light_eval and vdl_eval requests.
put("light_eval", "lit.json", """{"light_model": {"separate_specular": true},
 "material": {"specular": [1, 0.5, 0.25, 1], "shininess": 20}, "lights": [{}],
 "vertices": [{"position": [0, 0, -1], "normal": [0, 0, 1]}, {"position": [0, 0, -1], "normal": [0, 0, -1]},
              {"normal": [0, 0, -1], "front_facing": false}]}""")
put("light_eval", "spot-fixed.json", """{"path": "fixed", "color_material": {"mode": "ambient_and_diffuse"},
 "lights": [{"position": [0, 2, 0, 1], "spot_direction": [0, -1, 0], "spot_cutoff": 30, "spot_exponent": 8,
             "constant_attenuation": 1, "linear_attenuation": 0.5}, {"name": "rim", "diffuse": [0, 0, 1, 1]}],
 "back_material": {"shininess": 5},
 "vertices": [{"position": [0, 0, 0], "normal": [0, 1, 0], "color": [1, 0, 0, 1]}]}""")
put("light_eval", "bad-cutoff.json", '{"lights": [{}, {"name": "rim", "spot_cutoff": 120}]}')
put("light_eval", "not-object.json", "[1, 2]")
put("vdl_eval", "three-lights.json", """{"camera": {"position": [0, 1.7, 0], "direction": [0, 0, -2], "up": [0, 1, 0],
 "fov_y": 40, "aspect": 1.333}, "lights": [
  {"kind": "directional", "direction": [0, 0, 1], "controller": {"type": "gaze", "gain": 3}},
  {"kind": "point", "position": [10, 1.7, -10]},
  {"kind": "spot", "position": [0, 1.7, -30], "direction": [0, 0, 1],
   "controller": {"type": "beam", "dist_min": 1, "dist_max": 10, "c0": 5, "c1": 5, "c2": 6}}],
 "luminous": [{"center": [0, 1.7, -4], "normal": [0, 0, 1], "half_size": [0.6, 0.4], "c1": 5},
              {"center": [0, 1.7, 4], "normal": [0, 0, -1]}]}""")
put("vdl_eval", "one-light.json", '{"lights": [{"position": [0, 0, -3]}]}')
put("vdl_eval", "truncated.json", '{"camera": {"position": [0, 0, 0]}, "lights": [{"kind": "point", "position": [0,')

# --- display_spec and tracker_spec strings.
for i, spec in enumerate(("png:/tmp/frames,every=2", "fbdev:/dev/fb1,set-mode,pan", "fbdev,single-buffer",
                          "kms:/dev/dri/card0,connector=HDMI-A-1", "kms:/dev/dri/card0+/dev/dri/card1",
                          "kms,connector=HDMI-A-1+HDMI-A-2", "v4l2out:/dev/video1,output=0,format=XR24",
                          "25.175 640 656 752 800 480 490 492 525 -hsync -vsync",
                          "73.25 800 848 880 960 600 603 607 636 +hsync -vsync", "kms:+", "png:")):
    put("display_spec", f"spec-{i}", spec)
for i, spec in enumerate(("fob:/dev/ttyUSB0,baud=38400,hemisphere=forward,range=ert,mode=pos-angles",
                          "fob:/dev/ttyS0,birds=2,report=point,stall_ms=200,mode=pos-quat,range=72",
                          "usb:1209:0001,decoder=wrap920,interface=0,gyro_dps=2000",
                          "usb:1-2.3,decoder=gazelight,stall_ms=50", "replay:scenes/head-paths/a.csv,speed=max",
                          "replay:trace.jsonl,speed=2.5", "usb:zz:1", "fob:,baud=")):
    put("tracker_spec", f"spec-{i}", spec)
