#!/usr/bin/python3
"""Rewrites parts of a sixmat checkpoint as someone who hands it over could,
then recomputes the payload length and FNV-1a checksum, so that the file
passes every check a checksum can make (docs/checkpoints.md: the checksum
catches accidents, not attacks). Reads format version 2.

  craft_checkpoint.py IN OUT EDIT [EDIT...]

EDITs (applied in order):
  outputs-path=PATH      the trajectory's recorded name, with length 0, so
                         a resume would cut PATH
  animation-frames=N     the count of animation frames drawn so far
  camera-scale=X         the following camera's scale (a float, nan or inf)
  tracks=N               the recorder keeps only its first N entities' tracks
  step=N                 the step the state is at
  method=ID:SUBSTEPS     the method the run stepped with
  world-replace=OLD|NEW  replaces text in the world file it holds
  out-hint=TEXT          the run's --out it keeps as a hint (kept last in the
                         outputs, and only when there is one)
"""
import struct
import sys

FNV_OFFSET = 0xCBF29CE484222325


def fnv1a(data, h=FNV_OFFSET):
    for b in data:
        h ^= b
        h = (h * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


class Reader:
    def __init__(self, data):
        self.data, self.pos = data, 0

    def take(self, n):
        if self.pos + n > len(self.data):
            raise SystemExit("craft_checkpoint: the checkpoint ends early")
        out = self.data[self.pos:self.pos + n]
        self.pos += n
        return out

    def get(self, fmt):
        return struct.unpack("<" + fmt, self.take(struct.calcsize("<" + fmt)))[0]

    def string(self):
        return self.take(self.get("Q"))

    def left(self):
        return len(self.data) - self.pos


def put(fmt, x):
    return struct.pack("<" + fmt, x)


def put_string(b):
    return put("Q", len(b)) + b


def read_mark(r):
    if r.get("B") == 0:
        return None
    return {"path": r.string(), "bytes": r.get("Q"), "count": r.get("q"), "hash": r.get("Q")}


def write_mark(m):
    if m is None:
        return put("B", 0)
    return put("B", 1) + put_string(m["path"]) + put("Q", m["bytes"]) + put("q", m["count"]) + put("Q", m["hash"])


def read_outputs(body):
    r = Reader(body)
    o = {"every": r.get("q"), "trajectory": read_mark(r), "metrics": read_mark(r), "recorder": None}
    if r.get("B"):
        rec = {"last_metrics": r.get("q"), "last_track": r.get("q"), "tracks": []}
        for _ in range(r.get("Q")):
            rec["tracks"].append(r.take(24 * r.get("Q")))
        rec["track_every"] = r.get("q")
        rec["frames"] = r.get("q")
        rec["last_step"] = r.get("q")
        rec["frame_every"] = r.get("q")
        rec["camera_set"] = r.get("B")
        rec["camera_scale"] = r.get("d")
        rec["camera_centre"] = r.take(24)
        o["recorder"] = rec
    # Terrain contact by entity: flags, left_step, left_at, touching.
    o["contact"] = [r.take(1 + 8 + 24 + 4) for _ in range(r.get("Q"))]
    # The run's --out, when it was kept (older checkpoints end before it).
    o["out_hint"] = r.string() if r.left() else None
    if r.left():
        raise SystemExit("craft_checkpoint: %d bytes after the outputs" % r.left())
    return o


def write_outputs(o):
    out = put("q", o["every"]) + write_mark(o["trajectory"]) + write_mark(o["metrics"])
    rec = o["recorder"]
    out += put("B", 1 if rec else 0)
    if rec:
        out += put("q", rec["last_metrics"]) + put("q", rec["last_track"]) + put("Q", len(rec["tracks"]))
        for t in rec["tracks"]:
            out += put("Q", len(t) // 24) + t
        out += put("q", rec["track_every"]) + put("q", rec["frames"]) + put("q", rec["last_step"])
        out += put("q", rec["frame_every"]) + put("B", rec["camera_set"]) + put("d", rec["camera_scale"])
        out += rec["camera_centre"]
    out += put("Q", len(o["contact"])) + b"".join(o["contact"])
    if o["out_hint"] is not None:
        out += put_string(o["out_hint"])
    return out


def main():
    if len(sys.argv) < 4:
        raise SystemExit(__doc__)
    data = open(sys.argv[1], "rb").read()
    magic, version, mark, length, checksum = struct.unpack("<8sIIQQ", data[:32])
    if magic != b"SIXMATCK" or mark != 0x01020304 or version != 2:
        raise SystemExit("craft_checkpoint: not a checkpoint of version 2")
    r = Reader(data[32:])
    sections = []
    while r.left():
        sections.append([r.get("I"), r.string()])
    bodies = {tag: body for tag, body in sections}
    outputs = read_outputs(Reader(bodies[6]).string())
    for edit in sys.argv[3:]:
        key, _, value = edit.partition("=")
        if key == "outputs-path":
            outputs["trajectory"]["path"] = value.encode()
            outputs["trajectory"]["bytes"] = 0
            outputs["trajectory"]["hash"] = FNV_OFFSET  # the hash of nothing
        elif key == "animation-frames":
            outputs["recorder"]["frames"] = int(value)
        elif key == "camera-scale":
            outputs["recorder"]["camera_scale"] = float(value)
        elif key == "tracks":
            outputs["recorder"]["tracks"] = outputs["recorder"]["tracks"][: int(value)]
        elif key == "step":
            state = bytearray(bodies[4])
            state[0:8] = put("q", int(value))
            bodies[4] = bytes(state)
        elif key == "method":
            ident, substeps = map(int, value.split(":"))
            body = bytearray(bodies[5])
            body[0:8] = put("I", ident) + put("i", substeps)
            bodies[5] = bytes(body)
        elif key == "out-hint":
            outputs["out_hint"] = value.encode()
        elif key == "world-replace":
            old, _, new = value.partition("|")
            text = Reader(bodies[2]).string()
            if old.encode() not in text:
                raise SystemExit("craft_checkpoint: the world text has no %r" % old)
            bodies[2] = put_string(text.replace(old.encode(), new.encode(), 1))
        else:
            raise SystemExit("craft_checkpoint: unknown edit %r" % edit)
    bodies[6] = put_string(write_outputs(outputs))
    payload = b"".join(put("I", tag) + put_string(bodies[tag]) for tag, _ in sections)
    header = struct.pack("<8sIIQQ", magic, version, mark, len(payload), fnv1a(payload))
    open(sys.argv[2], "wb").write(header + payload)


if __name__ == "__main__":
    main()
