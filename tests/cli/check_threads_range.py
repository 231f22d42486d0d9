#!/usr/bin/env python3
"""--threads takes the case key's range and wording: every subcommand that has the option
refuses a count outside [0, 1024] at once with exit code 2 and the message --set threads=N
gives, instead of stalling or crashing on it."""
import re
import subprocess
import sys
import tempfile
import time

from tiny_case import Checks, write_case

rodbed = sys.argv[1]
check = Checks()


def run(*args):
    start = time.monotonic()
    res = subprocess.run([rodbed, *args], capture_output=True, text=True, timeout=60)
    return res, time.monotonic() - start


def reason(stderr):
    """What a range message says after naming the file and key."""
    m = re.search(r"value .* is outside the allowed range .*", stderr)
    return m.group(0) if m else None


with tempfile.TemporaryDirectory() as tmp:
    case = str(write_case(tmp))
    subcommands = [("info", []), ("pack", ["--out", f"{tmp}/p"]), ("run", ["--out", f"{tmp}/r"]),
                   ("bench", ["--steps", "10"]),
                   ("sweep", ["--out", f"{tmp}/s", "--velocities", "1.0"])]
    values = ["-1", "1025", "4096", "100000", "-1"]  # one per subcommand, each value once at least
    for (sub, extra), n in zip(subcommands, values):
        via_set, _ = run("info", case, "--set", f"threads={n}")
        want = reason(via_set.stderr)
        check(via_set.returncode == 2 and want is not None and "[0, 1024]" in want,
              f"--set threads={n} is refused with the range [0, 1024]")
        res, seconds = run(sub, case, "--threads", n, *extra)
        check(res.returncode == 2 and "--threads" in res.stderr and reason(res.stderr) == want
              and seconds < 20,
              f"{sub} --threads {n}: exit 2 with the same message ({res.returncode}, "
              f"{seconds:.1f} s: {res.stderr.strip()[:160]})")
    res, _ = run("info", case, "--threads", "1024")
    check(res.returncode == 0, "--threads 1024 (the top of the range) is accepted")
check.exit()
