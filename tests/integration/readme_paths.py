"""Every path a README names exists. A folder's README.md says what lives there;
a file it names in backticks (anything with a '/' or a source or document
extension) must be found: next to the README, under its src/ or include/ves/*/,
or from the repository's top. Brace and star forms (`src/x.{h,cpp}`, `src/x.*`)
must match at least one file. `../shared/` (outside the repository) is not
allowed: a README must not point outside the tree it ships in."""
import glob
import os
import re

from common import Checks, args

a = args()
checks = Checks("readme_paths")
top = a.source
EXT = r"\.(h|cpp|py|md|xml|xsd|idl|txt|cmake|sh|json|shape|sqlite|png|html|js|css)$"
# The installed tree, and the folders builds make (build/, build-fuzz/, ...): not in a clone.
INSTALLED = ("share/ves/", "lib/", "include/", "bin/", "P/", "PREFIX/", "build/", "build-")
SKIP_DIRS = {"build", "build-fuzz", "build-tsan", "build-asan", "out", ".git"}
# Names that stand for a user's own file or a file a command makes, not one of the tree.
MADE = re.compile(r"^(my-|out\.|trace\.|p\.csv|now\.|final\.|f\.png|run\.mp4|top\.png|orbit\.|report/|ck/|frames/|artifact/|kinds/|robustness/|"
                  r".*\.sqlite$|table\.|fits\.|contour\.|side-views\.|lines\.png|comparison\.md|difference\.png|.*\.slurm\.sh|checkpoint-|frame-|"
                  r".*FRAME|.*NAME|.*LABEL|\$)")


def expand(token):
    m = re.search(r"\{([^}]*)\}", token)
    if m:
        return [token[:m.start()] + alt + token[m.end():] for alt in m.group(1).split(",")]
    return [token]


def found(readme_dir, token):
    for t in expand(token):
        # A bare file name may live anywhere in the tree (a test, an image, a shape).
        if "/" not in t and t in basenames:
            return True
        bases = [readme_dir, top, os.path.join(readme_dir, "src")] + glob.glob(os.path.join(readme_dir, "include", "ves", "*")) + \
            glob.glob(os.path.join(top, "framework", "*", "include"))
        for b in bases:
            p = os.path.normpath(os.path.join(b, t))
            # A stem stands for its files (`framework/corba/signals`: signals.h, signals.cpp).
            if ("*" in t and glob.glob(p)) or os.path.exists(p) or glob.glob(p + ".*"):
                return True
    return False


readmes, basenames = [], set()
for root, dirs, files in os.walk(top):
    dirs[:] = [d for d in dirs if d not in SKIP_DIRS]
    basenames.update(files)
    if "README.md" in files:
        readmes.append(os.path.join(root, "README.md"))
checks.check(len(readmes) >= 25, f"READMEs found: {len(readmes)}")
named = 0
for readme in readmes:
    text = open(readme).read()
    here = os.path.dirname(readme)
    rel = os.path.relpath(readme, top)
    for token in re.findall(r"`([^`\s]+)`", text):
        token = token.rstrip(".,;:)")
        if token.startswith("../shared/"):
            checks.check(False, f"{rel}: names {token}, outside the repository")
            continue
        if "://" in token or "::" in token or "<" in token or token.startswith(("-", ".", "*")) or "=" in token or MADE.match(token):
            continue
        if token.startswith(INSTALLED) or token.endswith(".hh"):
            continue  # the installed tree (share/ves/..., lib/ves/...) or a file the build generates
        if not ("/" in token or re.search(EXT, token)):
            continue
        if token.startswith("/") or token.startswith("~"):
            continue  # a system path (/usr/...), not the tree's
        named += 1
        checks.check(found(here, token), f"{rel}: names `{token}`, which does not exist")
checks.check(named > 150, f"paths named in READMEs: {named}")
# The README's comparison with ARGoS states equal work, and where the figure came from.
top_readme = open(os.path.join(top, "README.md")).read()
checks.check('iterations="1"' in top_readme and "start-up left out" in top_readme and "28,100" not in top_readme,
             "the README compares with ARGoS at equal work, start-up left out")
checks.done()
