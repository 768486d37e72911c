"""`quicksand template KIND` prints a scene that runs as it is (issue 18), for every kind, at the
scale it prints (seconds: a sphere array, 60 grains deposited, a 30-grain quick condition).
Also `quicksand keys KIND` lists every key that the template names.

    check_templates.py QUICKSAND WORKDIR
"""
import json
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

binary, work = sys.argv[1], Path(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
failed = []
for kind in ("flow", "packing", "quick_condition"):
    text = subprocess.run([binary, "template", kind], check=True, capture_output=True, text=True).stdout
    scene = work / f"{kind}.toml"
    scene.write_text(text)
    t0 = time.monotonic()
    p = subprocess.run([binary, "run", str(scene), "--out", str(work / kind), "--quiet"], capture_output=True, text=True)
    wall = time.monotonic() - t0
    ok = p.returncode == 0 and (work / kind / "result.json").is_file()
    if ok:
        r = json.loads((work / kind / "result.json").read_text())
        ok = r["kind"] == kind
    print(f"{kind}: template {'runs' if ok else 'FAILS'} ({wall:.1f} s){'' if ok else ': ' + p.stderr.strip()}")
    if not ok:
        failed.append(kind)
    # Every key the template gives or comments out is one `quicksand keys` documents.
    keys = subprocess.run([binary, "keys", kind], check=True, capture_output=True, text=True).stdout
    listed = {line.split()[0] for line in keys.splitlines() if line and not line.startswith((" ", "kind = "))}
    section = ""
    for line in text.splitlines():
        m = re.match(r"^\[(\w+)\]", line)
        if m:
            section = m.group(1) + "."
        m = re.match(r"^(?:# )?(\w+) = ", line)
        if m and section + m.group(1) not in listed:
            failed.append(f"{kind}: {section + m.group(1)} not in quicksand keys")
            print(failed[-1])
sys.exit(1 if failed else 0)
