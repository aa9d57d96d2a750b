"""The portable build's objects use AVX and AVX-512 instructions only inside the kernels of
those targets, and only in functions with internal linkage: an inline function the linker merges
(a weak symbol) or any function outside the kernel files must run on every x86-64 processor.
Usage: isa_check.py OBJECT...  (the library's object files; the kernels' are named kernels_avx*)."""
import re
import subprocess
import sys

WIDE = re.compile(r"%[yz]mm\d+|\{k\d\}|%k\d")


def functions(obj):
    """{name: uses wide registers} for each function of an object file."""
    out, name = {}, None
    text = subprocess.run(["objdump", "-d", "--no-show-raw-insn", obj], capture_output=True, text=True, check=True).stdout
    for line in text.splitlines():
        m = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
        if m:
            name = m.group(1)
            out.setdefault(name, False)
        elif name and WIDE.search(line):
            out[name] = True
    return out


def bindings(obj):
    """{name: nm's type letter} (t: local, T: global, W/V: weak)."""
    out = {}
    for line in subprocess.run(["nm", obj], capture_output=True, text=True, check=True).stdout.splitlines():
        parts = line.split()
        if len(parts) == 3:
            out[parts[2]] = parts[1]
    return out


objects = [o for arg in sys.argv[1:] for o in arg.split(";") if o]  # CMake may pass them as one list
bad, kernel_functions = [], 0
for obj in objects:
    kernel = "kernels_avx" in obj
    kinds = bindings(obj)
    for name, wide in functions(obj).items():
        if wide and (not kernel or kinds.get(name, "t") not in "tr"):
            bad.append(f"{obj}: {name} ({kinds.get(name, '?')})")
        kernel_functions += kernel and wide
if kernel_functions == 0:
    print("no kernel uses AVX: the check would prove nothing (are the kernels' objects in the list?)")
    sys.exit(1)
if bad:
    print("AVX or AVX-512 code where any x86-64 processor may run it:\n  " + "\n  ".join(bad))
    sys.exit(1)
print(f"{len(objects)} objects: wide instructions in {kernel_functions} functions, all internal to the kernels")
