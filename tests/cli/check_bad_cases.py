#!/usr/bin/env python3
"""Each malformed case in DIR must make `rodbed info` exit with code 2 and print a message that
names the file and the key given in its '# expect-key:' line, and contains the text of an
optional '# expect-message:' line after it."""
import pathlib
import subprocess
import sys

rodbed, folder = sys.argv[1], pathlib.Path(sys.argv[2])
failures = 0
cases = sorted(folder.glob("*.yaml"))
for case in cases:
    lines = case.read_text().splitlines()
    key = lines[0].split("expect-key:", 1)[1].strip()
    message = ""
    if len(lines) > 1 and "expect-message:" in lines[1]:
        message = lines[1].split("expect-message:", 1)[1].strip()
    res = subprocess.run([rodbed, "info", str(case)], capture_output=True, text=True, timeout=60)
    ok = res.returncode == 2 and str(case) in res.stderr and key in res.stderr
    ok = ok and message in res.stderr
    print(f"{'ok  ' if ok else 'FAIL'} {case.name}: rc={res.returncode} {res.stderr.strip()}")
    failures += not ok
print(f"{len(cases) - failures} passed, {failures} failed")
sys.exit(1 if failures or len(cases) < 10 else 0)
