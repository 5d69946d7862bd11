#!/usr/bin/env python3
"""check_outputs.py SNAPCHECK DIR...: every file under DIR that carries a
final name (not a NAME.PID-N.part temporary) is whole: JSON parses, every CSV
row has the header's field count and the file ends with a newline, an MP4
holds every packet its index promises (ffprobe), a PNG has whole chunks up to
IEND, a PDF opens with pdfinfo, a snapshot stream opens and reads; a run folder with
summary.json holds the rest of its set. Prints what it checked."""
import csv, json, os, struct, subprocess, sys, zlib

snapcheck, dirs = sys.argv[1], sys.argv[2:]
bad, seen = [], {}

def run_ok(cmd):
    return subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0

def png_whole(p):
    with open(p, "rb") as f:
        b = f.read()
    if b[:8] != b"\x89PNG\r\n\x1a\n":
        return False
    i = 8
    while i + 12 <= len(b):
        n, kind = struct.unpack(">I4s", b[i:i + 8])
        body = b[i + 4:i + 8 + n]
        if i + 12 + n > len(b) or struct.unpack(">I", b[i + 8 + n:i + 12 + n])[0] != zlib.crc32(body):
            return False
        if kind == b"IEND":
            return i + 12 + n == len(b)
        i += 12 + n
    return False


for top in dirs:
    for root, _, files in os.walk(top):
        names = set(files)
        if "summary.json" in names:
            with open(os.path.join(root, "summary.json")) as f:
                s = json.load(f)
            # the marker names a complete set: what the run was asked to write is there
            # (a report's validation cases, WORK/validation/CASE, are asked for no snapshots)
            val_case = os.path.basename(os.path.dirname(os.path.abspath(root))) == "validation"
            for need in ("history.csv",) if val_case else ("history.csv", "snapshots.rcs"):
                if need not in names:
                    bad.append(f"{root}: summary.json without {need}")
        for n in files:
            p = os.path.join(root, n)
            if n.endswith(".part"):
                continue
            ext = os.path.splitext(n)[1]
            seen[ext] = seen.get(ext, 0) + 1
            try:
                if ext == ".json":
                    with open(p) as f:
                        json.load(f)
                elif ext == ".csv":
                    with open(p, newline="") as f:
                        rows = list(csv.reader(f))
                    if not rows or any(len(r) != len(rows[0]) for r in rows):
                        bad.append(f"{p}: a row without the header's {len(rows[0]) if rows else 0} fields")
                    with open(p, "rb") as f:
                        if not f.read().endswith(b"\n"):
                            bad.append(f"{p}: does not end with a newline")
                elif ext == ".mp4":
                    # every packet the index promises is in the file
                    r = subprocess.run(["ffprobe", "-v", "quiet", "-select_streams", "v:0", "-count_packets",
                                        "-show_entries", "stream=nb_frames,nb_read_packets", "-of", "csv=p=0", p],
                                       capture_output=True, text=True)
                    got = r.stdout.strip().split(",")
                    if r.returncode != 0 or len(got) != 2 or got[0] != got[1] or got[0] in ("", "0"):
                        bad.append(f"{p}: ffprobe: {r.stdout.strip()} (frames in index, packets read)")
                elif ext == ".png":
                    if not png_whole(p):
                        bad.append(f"{p}: not a whole PNG (chunks and CRCs up to IEND)")
                elif ext == ".pdf":
                    if not run_ok(["pdfinfo", p]):
                        bad.append(f"{p}: pdfinfo fails")
                elif ext == ".rcs":
                    if not run_ok([snapcheck, p]):
                        bad.append(f"{p}: not a whole snapshot stream")
            except Exception as e:  # noqa: BLE001 - any parse failure is a damaged file
                bad.append(f"{p}: {e}")
for b in bad:
    print("DAMAGED:", b)
print("checked:", ", ".join(f"{v} {k or 'other'}" for k, v in sorted(seen.items())))
sys.exit(1 if bad else 0)
