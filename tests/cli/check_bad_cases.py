#!/usr/bin/env python3
"""Bad input must give a clear error, never a crash: each case DIR/NAME.yaml runs one rodbed
command and must end with the expected exit code and a message naming the key and the file.

Header lines of a case (all '#' comments at the top):
  # expect-key: TEXT    must appear in stderr (the key, option or what is wrong)  [required]
  # expect-exit: N      the exit code (default 2, bad input)
  # args: WORDS         the command after `rodbed` (default: info {case})
  # expect-file: TEXT   must appear in stderr too (default: {case}; '-' for nothing)
  # expect-message: TEXT  must appear in stderr too (what the message says of the value)
{case} is the case file and {tmp} a fresh empty folder. A crash (a signal, an uncaught
exception, a hang) fails the case whatever it printed. With --docs FILE, every case must be a
row of the bad-input table in FILE. The summary line: tried / clear error / crash."""
import pathlib
import shlex
import subprocess
import sys
import tempfile

rodbed, folder = sys.argv[1], pathlib.Path(sys.argv[2])
docs = pathlib.Path(sys.argv[sys.argv.index("--docs") + 1]) if "--docs" in sys.argv else None
CRASH_MARKS = ("terminate called", "Segmentation fault", "Assertion", "core dumped",
               "AddressSanitizer", "runtime error:")


def header(case):
    fields = {}
    for line in case.read_text().splitlines():
        if not line.startswith("#"):
            break
        key, sep, value = line[1:].partition(":")
        if sep and (key.strip().startswith("expect-") or key.strip() == "args"):
            fields[key.strip()] = value.strip()
    return fields


cases = sorted(folder.glob("*.yaml"))
failures, crashes = [], []
documented = docs.read_text() if docs and docs.exists() else ""
for case in cases:
    h = header(case)
    with tempfile.TemporaryDirectory() as tmp:
        def fill(text):
            return text.replace("{case}", str(case)).replace("{tmp}", tmp)
        args = [fill(a) for a in shlex.split(h.get("args", "info {case}"))]
        want_exit = int(h.get("expect-exit", "2"))
        key = fill(h["expect-key"])
        file = fill(h.get("expect-file", "{case}"))
        message = fill(h.get("expect-message", ""))
        try:
            res = subprocess.run([rodbed, *args], capture_output=True, text=True, timeout=60)
            rc, err = res.returncode, res.stderr
        except subprocess.TimeoutExpired:
            rc, err = None, "(no answer within 60 s)"
    crashed = rc is None or rc < 0 or rc >= 128 or any(m in err for m in CRASH_MARKS)
    ok = (not crashed and rc == want_exit and key in err and (file == "-" or file in err)
          and message in err)
    if docs and f"`{case.stem}`" not in documented:
        ok = False
        err += f"\n(not listed in {docs})"
    print(f"{'ok  ' if ok else 'FAIL'} {case.stem}: rc={rc} {err.strip()}")
    if crashed:
        crashes.append(case.stem)
    if not ok:
        failures.append(case.stem)
print(f"tried {len(cases)} / clear error {len(cases) - len(failures)} / crash {len(crashes)}")
if failures:
    print("failed: " + ", ".join(failures))
sys.exit(1 if failures or len(cases) < 60 else 0)
