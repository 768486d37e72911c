"""docs/scene-reference.md is what `quicksand keys --markdown` prints now (issue 18): the key
reference is generated from the scene readers, and this fails as soon as the committed page is stale.

    check_reference.py QUICKSAND ROOT
"""
import difflib
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "validation"))
import qsrun  # noqa: E402

binary, root = sys.argv[1], Path(sys.argv[2])
page = root / "docs" / "scene-reference.md"
now = qsrun.call(binary, ["keys", "--markdown"], check=True).stdout
committed = page.read_text() if page.exists() else ""
if now != committed:
    sys.stdout.writelines(difflib.unified_diff(committed.splitlines(True), now.splitlines(True),
                                               str(page), "quicksand keys --markdown", n=1))
    print(f"\n{page} is stale: regenerate it with\n  {binary} keys --markdown > docs/scene-reference.md")
    sys.exit(1)
print(f"{page.name}: current ({len(now.splitlines())} lines)")
