"""`quicksand template KIND` prints a scene that runs as it is (issue 18), for every kind, at the
scale it prints (seconds: a sphere array, 60 grains deposited, a 30-grain quick condition).
Also `quicksand keys KIND` lists every key that the template names.

    check_templates.py QUICKSAND WORKDIR
"""
import re
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "validation"))
import qsrun  # noqa: E402

binary, work = sys.argv[1], Path(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
failed = []
for kind in ("flow", "packing", "quick_condition"):
    text = qsrun.call(binary, ["template", kind], check=True).stdout
    scene = work / f"{kind}.toml"
    scene.write_text(text)
    p = qsrun.run(binary, scene, work / kind, overwrite=False)  # a fresh folder: no --overwrite
    ok = p.ok and (work / kind / "result.json").is_file()
    if ok:
        ok = p.result()["kind"] == kind
    print(f"{kind}: template {'runs' if ok else 'FAILS'} ({p.wall_s:.1f} s){'' if ok else ': ' + p.stderr.strip()}")
    if not ok:
        failed.append(kind)
    # Every key the template gives or comments out is one `quicksand keys` documents.
    keys = qsrun.call(binary, ["keys", kind], check=True).stdout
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
