"""The light and planning layers' footprint on the emulated Cortex-M boards: tables per build.

    python tests/benchmarks/firmware_footprint.py [--build-types MinSizeRel,Release]

For each build type, the images of examples/firmware that scripts/firmware.sh builds (it is run
where they are missing: build/firmware for MinSizeRel, build/firmware-<type> otherwise) are measured:
text, data and bss (arm-none-eabi-size), the heap's and the stack's high water and the instructions
of each step, which the image prints itself when QEMU runs it with -icount shift=0 (QEMU executes
one instruction per nanosecond of virtual time, and the board's 25 MHz timer counts them, in steps
of 40). Instructions are not cycles: a real chip's time follows from its instructions per cycle,
its clock and its memory's wait states, which QEMU does not model. The first table is certify's
(the light layer), the second plan's (the planning layer: solves with the SQP engine, a Planner's
cold plan and warm replan). A third splits each image's code and constants (what would be in flash)
by the library they come from, from the linker's map (input sections, before the linker merges
unwinding-table entries: their sum is a little more than text + data).
"""

import argparse
import collections
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
BOARDS = [
    ("cortex-m7", "mps2-an500", "Cortex-M7, FPv5-D16 (double in hardware)"),
    ("cortex-m4f", "mps2-an386", "Cortex-M4F, FPv4-SP-D16 (double in software)"),
]
OPTIMIZATION = {"MinSizeRel": "-Os", "Release": "-O3", "RelWithDebInfo": "-O2 -g", "Debug": "-O0 -g"}
STEP = re.compile(
    r"^measure (\w+) (.+?): (\d+) (\w+)( per tick)?, (\d+) allocations(?:, (\d+) bytes of stack)?$"
)
MEMORY = re.compile(r"^measure memory: heap high water (\d+) bytes, stack high water (\d+) bytes$")
# An input section in the map: its name, then (on the same line or the next) address, size, origin.
SECTION = re.compile(r"^ (\.\S+)\s*\n?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$", re.M)
IN_FLASH = (".vectors", ".text", ".rodata", ".ARM.exidx", ".ARM.extab", ".preinit_array", ".init_array",
            ".fini_array", ".data")
PROGRAMS = ("certify", "plan")
# plan's result line of a solve: its label, status and iterations.
SOLVED = re.compile(r"^result (.+?): status (\w+), engine \w+, degree \d+, iterations (\d+),")
ORIGINS = {
    "libomnitraj_trajectory.a": "omnitraj light layer, with Eigen's code",
    "libomnitraj_plan.a": "omnitraj planning layer, with Eigen's code",
    "libc_nano.a": "newlib-nano libc (printf, malloc, string)",
    "libm.a": "libm (pow, cos, sqrt)",
    "libstdc++.a": "libstdc++ (exceptions, std::string, new)",
    "libsupc++.a": "libstdc++ (exceptions, std::string, new)",
    "libgcc.a": "libgcc (unwinder, 64-bit division, soft double)",
}


def work_dir(build_type):
    return ROOT / "build" / ("firmware" if build_type == "MinSizeRel" else f"firmware-{build_type}")


def ensure_built(build_type):
    work = work_dir(build_type)
    if all((work / toolchain / f"{program}.txt").is_file() for toolchain, _, _ in BOARDS for program in PROGRAMS):
        return work
    print(f"building the {build_type} images: bash scripts/firmware.sh {work} {build_type}", file=sys.stderr)
    subprocess.run(["bash", str(ROOT / "scripts" / "firmware.sh"), str(work), build_type], check=True,
                   stdout=sys.stderr)
    return work


def size(image):
    lines = subprocess.run(["arm-none-eabi-size", str(image)], check=True, capture_output=True,
                           text=True).stdout.splitlines()
    text, data, bss = (int(v) for v in lines[1].split()[:3])
    return text, data, bss


def measures(output):
    steps, memory = {}, None
    for line in output.splitlines():
        if m := STEP.match(line):
            steps[(m.group(1), m.group(2))] = {"count": int(m.group(3)), "allocations": int(m.group(6)),
                                               "stack": int(m.group(7)) if m.group(7) else None}
        elif m := MEMORY.match(line):
            memory = (int(m.group(1)), int(m.group(2)))
    if memory is None or not steps:
        raise SystemExit("firmware_footprint: the image's output has no measure lines")
    return steps, memory


def iterations(output):
    return {m.group(1): (m.group(2), int(m.group(3))) for line in output.splitlines() if (m := SOLVED.match(line))}


def plan_row(work, toolchain, board, core, build_type):
    """plan's row: the image, its memory and what each solve took."""
    output = (work / toolchain / "plan.txt").read_text()
    steps, (heap, stack) = measures(output)
    solved = iterations(output)
    text, data, bss = size(work / toolchain / "examples" / "plan")

    def solve(step, label):
        status, count = solved[label]
        return f"{steps[(step, label)]['count']:,} ({count}{'' if status == 'solved' else ', ' + status})"

    return [
        board, core, OPTIMIZATION.get(build_type, build_type), f"{text:,}", f"{data:,}", f"{bss:,}", f"{heap:,}",
        f"{stack:,}", solve("solve", "scenario 1 degree 4"), solve("solve", "scenario 2 degree 4"),
        solve("solve", "scenario 1 degree 8"), solve("solve", "scenario 1 degree 4 global search"),
        solve("plan", "replanning cold at t = 0 s"),
        solve("plan", "replanning warm at t = 0.02 s"),
        str(steps[("solve", "scenario 1 degree 4")]["allocations"]),
    ]


def composition(map_file):
    body = map_file.read_text().split("Linker script and memory map", 1)[1]
    parts = collections.Counter()
    for m in SECTION.finditer(body):
        name, origin = m.group(1), m.group(4).strip()
        if not name.startswith(IN_FLASH):
            continue
        library = re.sub(r"\(.*", "", origin.rsplit("/", 1)[-1])
        parts[ORIGINS.get(library, "the example and its board support")] += int(m.group(3), 16)
    return parts


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build-types", default="MinSizeRel,Release",
                        help="comma-separated CMake build types (default: MinSizeRel,Release)")
    args = parser.parse_args()

    rows, plan_rows, parts = [], [], {}
    for build_type in args.build_types.split(","):
        work = ensure_built(build_type)
        for toolchain, board, core in BOARDS:
            image = work / toolchain / "examples" / "certify"
            steps, (heap, stack) = measures((work / toolchain / "certify.txt").read_text())
            text, data, bss = size(image)

            def count(step, label):
                return steps[(step, label)]["count"]

            paper = (count("certify", "scenario 1 published"), count("certify", "scenario 2 published"))
            rows.append([
                board, core, OPTIMIZATION.get(build_type, build_type), f"{text:,}", f"{data:,}", f"{bss:,}",
                f"{heap:,}", f"{stack:,}", f"{paper[0]:,} / {paper[1]:,}",
                f"{count('certify', 'scenario 1 bent to degree 8'):,}",
                f"{count('certify', 'scenario 1 bent to degree 12'):,}",
                str(steps[("certify", "scenario 1 published")]["allocations"]),
                f"{count('validate', 'scenario 1 published'):,}",
                f"{count('construct', 'scenario 1 published'):,}",
                f"{count('cost', 'scenario 1 published'):,}",
                f"{count('follow', 'scenario 1 published'):,}",
            ])
            parts[(board, build_type, "certify")] = composition(image.parent / "certify.map")
            plan_rows.append(plan_row(work, toolchain, board, core, build_type))
            parts[(board, build_type, "plan")] = composition(image.parent / "plan.map")

    print("| board | core | build | text [B] | data [B] | bss [B] | heap high water [B] "
          "| stack high water [B] | certify, degree 4: scenario 1 / 2 [instructions] | certify, degree 8 "
          "| certify, degree 12 | heap calls per certificate (degree 4) | validate | build the trajectory "
          "| J | follow, per 1 kHz tick |")
    print("|" + "---|" * len(rows[0]))
    for row in rows:
        print("| " + " | ".join(row) + " |")

    print()
    print("| board | core | build | text [B] | data [B] | bss [B] | heap high water [B] | stack high water [B] "
          "| solve, degree 4, scenario 1 [instructions (SQP iterations)] | scenario 2 | scenario 1, degree 8 "
          "| scenario 1, global search (one thread) | Planner, cold plan (degree 6, 3 moving obstacles) "
          "| warm replan 20 ms later "
          "| heap calls per solve (scenario 1) |")
    print("|" + "---|" * len(plan_rows[0]))
    for row in plan_rows:
        print("| " + " | ".join(row) + " |")

    print()
    columns = list(parts)
    origins = sorted({o for p in parts.values() for o in p},
                     key=lambda o: -max(p[o] for p in parts.values()))
    print("| in flash [B] | " + " | ".join(f"{board} {OPTIMIZATION.get(t, t)} {p}" for board, t, p in columns)
          + " |")
    print("|" + "---|" * (len(columns) + 1))
    for origin in origins:
        print(f"| {origin} | " + " | ".join(f"{parts[c][origin]:,}" for c in columns) + " |")


if __name__ == "__main__":
    main()
