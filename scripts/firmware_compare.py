"""Compares a board's result lines with the host's to a tolerance, for the programs whose last digits
depend on the C library (scripts/firmware.sh).

    python3 scripts/firmware_compare.py HOST.txt BOARD.txt [--tolerance 1e-9]

Why not to the last digit: a plan's starting points, routes and QP rotations call atan2, acos, cos,
sin and hypot, which neither glibc nor newlib rounds correctly, and the two differ in the last
bit for some arguments (1 ulp, e.g. atan2(0.9487, -0.3162)). The SQP converges from either
start to the same optimum, but its last iterate, and so J and the margins, differ in their last
digit or two. Everything else must be equal: the text, and every integer (status, iterations,
degree, which constraint is worst). Each number with a point or an exponent may differ by
tolerance times the larger of its two values and 1 (the margins of active constraints are zero
to rounding, so a relative test alone would compare rounding errors).
"""

import argparse
import re
import sys

NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?|[-+]?(?:inf|nan)\b")


def parts(line):
    """The line's text between numbers and its numbers, each as written."""
    return NUMBER.split(line), NUMBER.findall(line)


def results(path):
    with open(path) as f:
        return [line.rstrip("\n") for line in f if line.startswith("result")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("host")
    parser.add_argument("board")
    parser.add_argument("--tolerance", type=float, default=1e-9)
    args = parser.parse_args()

    host, board = results(args.host), results(args.board)
    if len(host) != len(board):
        sys.exit(f"{len(host)} result lines on the host, {len(board)} on the board")
    exact, largest, failures = 0, (0.0, ""), []
    for h, b in zip(host, board):
        if h == b:
            exact += 1
            continue
        (h_text, h_numbers), (b_text, b_numbers) = parts(h), parts(b)
        same = h_text == b_text and len(h_numbers) == len(b_numbers)
        for x, y in zip(h_numbers, b_numbers) if same else ():
            if not re.search(r"[.eE]", x + y) or "n" in x + y:  # integers, inf and nan: alike
                same = same and x == y
                continue
            difference = abs(float(x) - float(y)) / max(1.0, abs(float(x)), abs(float(y)))
            same = same and difference <= args.tolerance
            largest = max(largest, (difference, h))
        if not same:
            failures.append(f"< {h}\n> {b}")
    if failures:
        print("\n".join(failures))
        sys.exit(f"{len(failures)} result lines differ beyond {args.tolerance:g} (< host, > board)")
    print(f"all {len(host)} result lines equal the host's: {exact} to the last digit, the rest within "
          f"{args.tolerance:g} (largest difference {largest[0]:.2g}{', in: ' + largest[1] if largest[1] else ''})")


if __name__ == "__main__":
    main()
