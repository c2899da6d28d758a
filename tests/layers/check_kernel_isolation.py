#!/usr/bin/env python3
"""The pass kernel is compiled three times (renderer/CMakeLists.txt): portable, x86-64-v3 and
x86-64-v4, and chosen at run time by what the CPU has. Code the three share by name (an inline
function outside `inline namespace ZBUF_KERNEL_ABI`, a std::vector member instantiated for a
type of the pipeline's) is compiled in each, and the linker keeps one copy for all: if it keeps
the v4 build's, the v3 kernel calls AVX-512 code on an AVX2 machine, or the portable one calls
AVX2 code on a CPU without it, and the program dies of an illegal instruction there, not here.

This reads a linked program's machine code (objdump) and checks each function's instructions
against the lowest CPU level that may run it: its own name's level (kernel_x86_64_v3 /
abi_x86_64_v3, ..._v4) if it is a kernel's, else the lowest level among its direct callers, or
the baseline if it has none (called through a pointer, or from outside). It prints every
function whose instructions need more, with one instruction and one caller of each.

Usage: check_kernel_isolation.py PROGRAM...    exit 0 clean, 1 a violation, 77 skipped
       check_kernel_isolation.py --expect NAME PROGRAM   exit 0 if a violation names NAME (the
       check's own test, on tests/layers/kernel_isolation), else 1
"""
import re
import shutil
import subprocess
import sys

SKIP = 77

# Instructions of x86-64-v3 beyond the baseline (AVX, AVX2, FMA, BMI1/2, LZCNT, MOVBE; VEX
# encodings start with v), and marks of AVX-512 (EVEX: zmm, mask and upper registers,
# embedded broadcast, the 32/64-bit element moves, ternary logic).
# (Not tzcnt: its encoding is rep bsf, which gcc emits for the baseline where the operand is
# not zero, and which older CPUs run as bsf, with the same result.)
V3_SCALAR = {"andn", "bextr", "blsi", "blsmsk", "blsr", "bzhi", "lzcnt", "movbe", "mulx", "pdep", "pext",
             "rorx", "sarx", "shlx", "shrx"}
V4_MARK = re.compile(r"%zmm|%k[0-7]\b|%[xy]mm(1[6-9]|2[0-9]|3[01])\b|\{1to\d+\}|\bvmovdq[au](32|64)\b|\bvpternlog")
HEADER = re.compile(r"^([0-9a-f]+) <(.+)>:$")
CALL = re.compile(r"^(call|jmp)\s+[0-9a-f]+ <(.+)>$")  # a name holds '>' of its templates


def name_level(name):
    if "x86_64_v4" in name:
        return 4
    if "x86_64_v3" in name:
        return 3
    return 0


def instruction_level(text):
    if V4_MARK.search(text):
        return 4
    mnemonic = text.split()[0] if text.split() else ""
    if mnemonic.startswith("v") and mnemonic not in ("verr", "verw") or "%ymm" in text or mnemonic in V3_SCALAR:
        return 3
    return 0


def check(program, expect=None):
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", program], capture_output=True, text=True)
    if out.returncode != 0:
        print(f"{program}: objdump failed: {out.stderr.strip()}")
        return False
    needs = {}    # function -> (level, an instruction needing it)
    callers = {}  # function -> {caller}
    current = None
    for line in out.stdout.splitlines():
        header = HEADER.match(line)
        if header:
            current = header.group(2)
            continue
        if current is None or "\t" not in line:
            continue
        text = line.split("\t", 1)[1].strip()
        level = instruction_level(text)
        if level > needs.get(current, (0, ""))[0]:
            needs[current] = (level, text)
        call = CALL.search(text)
        if call:
            target = re.sub(r"\+0x[0-9a-f]+$", "", call.group(2))
            if target != current:
                callers.setdefault(target, set()).add(current)
    bad = []
    for function, (level, text) in needs.items():
        own = name_level(function)
        if own:
            allowed, via = own, "its name"
        elif function in callers:
            low = min(callers[function], key=name_level)
            allowed, via = name_level(low), "called from " + low
        else:
            allowed, via = 0, "no direct caller"
        if level > allowed:
            bad.append(f"{program}: {function}\n    needs x86-64-v{level} ({text}), may run at "
                       f"{'x86-64-v' + str(allowed) if allowed else 'the baseline'}: {via}")
    for b in sorted(bad):
        print(b)
    if expect is not None:
        found = any(b.split("\n")[0].find(expect) >= 0 for b in bad)
        print(f"{program}: a violation by {expect} {'found, as expected' if found else 'NOT found'}")
        return found
    if not bad:
        print(f"{program}: {len(needs)} functions use AVX or AVX-512, each only where its name or its callers allow")
    return not bad


def main():
    args = sys.argv[1:]
    expect = None
    if args[:1] == ["--expect"] and len(args) >= 3:
        expect, args = args[1], args[2:]
    if not args:
        print(__doc__)
        return 2
    if shutil.which("objdump") is None:
        print("skipped: objdump is not installed")
        return SKIP
    ok = True
    for program in args:
        arch = subprocess.run(["objdump", "-f", program], capture_output=True, text=True).stdout
        if "x86-64" not in arch:
            print(f"skipped: {program} is not an x86-64 program")
            return SKIP
        ok = check(program, expect) and ok
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
