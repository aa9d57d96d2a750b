#!/usr/bin/env python3
"""Checks that the README is what it says.

  readme_check.py quick-start README SPLINEPACE PYTHON PYTHONPATH
      runs the README's Quick start block as printed, line by line, in an empty folder, with
      `splinepace` on PATH and `python3` being PYTHON with the module on PYTHONPATH (as the
      set-up paragraph tells a user to do), and checks what each task says it makes;
  readme_check.py help-order README SPLINEPACE
      checks that the groups of `splinepace sample --help` are headings of the README in the
      same order.
"""
import csv
import io
import os
import re
import subprocess
import sys
import tempfile


def fail(message):
    print("readme_check: " + message, file=sys.stderr)
    sys.exit(1)


def section(text, heading):
    """The text under `## heading`, up to the next heading of that level."""
    match = re.search(r"^## " + re.escape(heading) + r"\n(.*?)(?=^## )", text, re.S | re.M)
    if not match:
        fail("no '## %s' section" % heading)
    return match.group(1)


def quick_start_lines(text):
    blocks = re.findall(r"^```sh\n(.*?)^```", section(text, "Quick start"), re.S | re.M)
    if len(blocks) != 1:
        fail("the Quick start has %d sh blocks, expected 1" % len(blocks))
    lines = [line for line in blocks[0].splitlines() if line.strip()]
    if len(lines) != 6:
        fail("the Quick start has %d lines, expected a file and five tasks" % len(lines))
    return lines


def rows(text):
    return list(csv.reader(io.StringIO(text)))


def check_quick_start(readme, splinepace, python, pythonpath):
    lines = quick_start_lines(open(readme, encoding="utf-8").read())
    with tempfile.TemporaryDirectory() as work:
        bin_dir = os.path.join(work, "bin")
        os.mkdir(bin_dir)
        os.symlink(os.path.abspath(splinepace), os.path.join(bin_dir, "splinepace"))
        os.symlink(python, os.path.join(bin_dir, "python3"))
        env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""), PYTHONPATH=pythonpath)
        outputs = []
        for line in lines:
            r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", line], cwd=work, env=env,
                               capture_output=True, text=True, timeout=120)
            if r.returncode != 0 or r.stderr:
                fail("'%s' exited %d: %s" % (line, r.returncode, r.stderr.strip()))
            outputs.append(r.stdout)

        # 1. 50 points at constant speed, x,y, from the first point to the last.
        points = rows(open(os.path.join(work, "points.csv")).read())
        if points[0] != ["x", "y"] or len(points) != 51:
            fail("task 1 wrote %d rows with header %s" % (len(points), points[0]))
        if points[1] != ["0", "0"] or points[-1] != ["30", "10"]:
            fail("task 1 does not run from (0, 0) to (30, 10): %s .. %s" % (points[1], points[-1]))
        # 2. The SVG path: 50 rows on stdout, ending at the path's end.
        svg = rows(outputs[2])
        if svg[0] != ["x", "y"] or len(svg) != 51 or svg[-1] != ["80", "0"]:
            fail("task 2 printed %d rows ending %s" % (len(svg), svg[-1]))
        # 3. Every 5 units: consecutive chords at most 5 (a chord is shorter than its arc), the
        #    last row the end point.
        every = [[float(v) for v in row] for row in rows(outputs[3])[1:]]
        chords = [((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2) ** 0.5 for a, b in zip(every, every[1:])]
        if every[-1] != [30.0, 10.0] or max(chords) > 5.0 or min(chords[:-1]) < 4.0:
            fail("task 3 chords %s" % chords)
        # 4. 121 frames over 2 s.
        frames = rows(outputs[4])
        if frames[0] != ["time", "x", "y"] or len(frames) != 122 or frames[-1] != ["2", "30", "10"]:
            fail("task 4 printed %d rows ending %s" % (len(frames), frames[-1]))
        # 5. Python: the same numbers as task 1.
        numbers = re.findall(r"[-+]?[0-9.]+(?:e[-+]?[0-9]+)?", outputs[5])
        if len(numbers) != 100:
            fail("task 5 printed %d numbers, expected 50 x and 50 y" % len(numbers))
        xs = [float(v) for v in numbers[:50]]
        # NumPy prints 8 digits after the point, rounded: 5e-9 at most, where task 1's CSV has
        # every digit of the same double.
        if any(abs(a - float(p[0])) > 5e-9 for a, p in zip(xs, points[1:])):
            fail("task 5's x differ from task 1's")


def check_help_order(readme, splinepace):
    help_text = subprocess.run([splinepace, "sample", "--help"], capture_output=True, text=True, check=True).stdout
    groups = [line[:-1] for line in help_text.splitlines()
              if line.endswith(":") and not line.startswith(" ") and line not in ("Options:",)
              and not line.startswith("Usage")]
    if len(groups) < 5:
        fail("found only the groups %s in sample --help" % groups)
    headings = [m.group(1) for m in re.finditer(r"^#{2,3} (.+)$", open(readme, encoding="utf-8").read(), re.M)]
    places = []
    for group in groups:
        if group not in headings:
            fail("sample --help's group '%s' is not a README heading (headings: %s)" % (group, headings))
        places.append(headings.index(group))
    if places != sorted(places):
        fail("the README's sections %s are not in sample --help's order %s"
             % ([headings[p] for p in sorted(places)], groups))


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[1] == "quick-start":
        check_quick_start(*sys.argv[2:])
    elif len(sys.argv) == 4 and sys.argv[1] == "help-order":
        check_help_order(*sys.argv[2:])
    else:
        fail(__doc__)
