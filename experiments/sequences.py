"""Animated strips of a results folder's frame sequences. For each point whose folder holds
frames/<NNN>/ (reflection.png, truth.png and error.png, written by occam run for points with
several frames), one animated PNG sequences/<point>.png: the method's reflection, the ground
truth and the position error side by side, frame after frame. Pillow (Debian's python3-pil)
encodes the APNG."""
import os

from PIL import Image

PARTS = ("reflection", "truth", "error")
GAP = 4  # white pixels between the three images
FRAME_MS = 250


def strip(frame_dir):
    images = [Image.open(os.path.join(frame_dir, p + ".png")).convert("RGB") for p in PARTS]
    width = sum(i.width for i in images) + GAP * (len(images) - 1)
    out = Image.new("RGB", (width, max(i.height for i in images)), (255, 255, 255))
    x = 0
    for image in images:
        out.paste(image, (x, 0))
        x += image.width + GAP
    return out


def write_sequences(folder, points):
    """Writes sequences/<point>.png for each of `points` (the results table's) with frames; a
    point folder of an earlier plan left in the folder is not the table's and gets none. Returns
    the files written."""
    written = []
    for point in sorted(points):
        frames_dir = os.path.join(folder, point, "frames")
        if not os.path.isdir(frames_dir):
            continue
        names = sorted(n for n in os.listdir(frames_dir)
                       if all(os.path.exists(os.path.join(frames_dir, n, p + ".png")) for p in PARTS))
        if not names:
            continue
        strips = [strip(os.path.join(frames_dir, n)) for n in names]
        os.makedirs(os.path.join(folder, "sequences"), exist_ok=True)
        name = os.path.join("sequences", point + ".png")
        strips[0].save(os.path.join(folder, name), save_all=True, append_images=strips[1:],
                       duration=FRAME_MS, loop=0)
        written.append(name)
    return written
