#!/usr/bin/env python3
"""Contact strip of a soft-object image sequence: python3 experiments/gen/soft_contact_strip.py NAME
tiles every STEP-th frame of results/thesis/NAME/images/ (sorted by sweep point, i.e. by frame)
into results/thesis/NAME/contact_strip.png with oiiotool (openimageio-tools), COLS frames a row,
over a white background. With --prune it then deletes every frame but each KEEP-th and the last
(the subset committed under results/; a run of the config renders them all). Layouts below."""
import glob
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
# name: (step, columns) -> the strip shows frames 0, step, 2 step, ... (and the last frame)
# name: (step, columns, keep)
LAYOUT = {
    "soft_droplets": (9, 6, 3),     # strip: frames 0, 9, ..., 99 (12); committed: 0, 3, ..., 99 (34)
    "soft_particles": (8, 7, 4),    # strip: frames 0, 8, ..., 152, 159 (21); committed: 0, 4, ..., 156, 159 (41)
    "soft_blob_params": (1, 3, 1),  # Figure 5.2: R down, tau across; all 9 committed
}


def strip(out_dir, kind, out_name, step, cols, keep, prune):
    """One strip of the images of one kind (e.g. p0042_droplets_render.png: kind "render")."""
    frames = sorted(glob.glob(os.path.join(out_dir, "images", f"p*_{kind}.png")))
    if not frames:
        return False
    pick = frames[::step]
    if frames[-1] not in pick:
        pick.append(frames[-1])
    cols = min(cols, len(pick))
    rows = (len(pick) + cols - 1) // cols
    out = os.path.join(out_dir, out_name)
    # Each frame over white (the renders are RGBA with a transparent background), then a mosaic.
    args = ["oiiotool"]
    for f in pick:
        args += [f, "--ch", "R,G,B,A", "--pattern", "constant:color=1,1,1,1", "{TOP.width}x{TOP.height}", "4",
                 "--over", "--ch", "R,G,B"]
    args += ["--mosaic:pad=2", f"{cols}x{rows}", "-o", out]
    subprocess.run(args, check=True)
    print("wrote", os.path.relpath(out, ROOT), f"({len(pick)} frames:",
          ", ".join(os.path.basename(p).split("_")[0] for p in pick) + ")")
    if prune:
        kept = frames[::keep]
        if frames[-1] not in kept:
            kept.append(frames[-1])
        for f in frames:
            if f not in kept:
                os.remove(f)
        print(f"kept {len(kept)} of {len(frames)} {kind} frames (every {keep}th and the last)")
    return True


def main():
    name = sys.argv[1] if len(sys.argv) > 1 else "soft_droplets"
    step, cols, keep = LAYOUT[name]
    out_dir = os.path.join(ROOT, "results", "thesis", name)
    prune = "--prune" in sys.argv
    # Embree renders of the extracted surface, and direct surface renderings of the field (chapter 4)
    if not strip(out_dir, "render", "contact_strip.png", step, cols, keep, prune):
        sys.exit(f"no images in {out_dir}/images: run build/bin/voxlab run configs/thesis/{name}.yaml first")
    strip(out_dir, "dsr_image", "contact_strip_dsr.png", step, cols, keep, prune)
    if prune:  # DSR's geometry channel (normals, hits, depth) is for metrics, not for viewing
        for f in glob.glob(os.path.join(out_dir, "images", "p*_dsr_geometry.png")):
            os.remove(f)


if __name__ == "__main__":
    main()
