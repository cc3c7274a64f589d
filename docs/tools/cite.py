#!/usr/bin/env python3
"""Rewrite internal source names into the citations of docs/REFERENCES.md.

Run from anywhere inside the repository:

    python3 docs/tools/cite.py          # rewrite the tracked files in place
    python3 docs/tools/cite.py --check  # only report; exit 1 if a file would change

then `cargo fmt --all` (a citation can lengthen a line of code) and
regenerate the C header from the rewritten Rust doc comments
(`DC_BLESS=1 cargo test -p ffi-tests --test header`; the script rewrites
only the context-free forms in include/demcontact.h itself).

The script is idempotent: a second run changes nothing. It handles

- the three primary sources by number ("seed" followed by 000, 001 or 002)
  -> their keys Persson2015, Persson2013 and TriaxialVoigt;
- "the seed", "the seed's", "cf. seed Fig." and the like -> the key of the
  nearest primary source cited before that point in the same file (or
  after it, or a per-file default when the file cites none);
- "Seed value" (the published value of a parameter) -> "Published value";
  the C header gets the numbered and path forms only: regenerate it after
  the run (see above) for the word forms of its doc comments;
- the path of the former physics notes (a file in the sibling folder
  "shared") -> docs/REFERENCES.md (REFERENCES.md inside docs/);
- the name of those notes followed by an equation-set letter (H, TN, ...)
  -> "docs/REFERENCES.md H" and so on; without a letter, the letter of the
  nearest set named before (or after) it in the same file.

Anything the rules cannot resolve is listed and makes the script exit 2,
so new phrasings are noticed instead of being guessed. The patterns are
written so that this file does not contain the phrases it removes (the
check in tests/references.rs scans every tracked file, this one included).
"""

import os
import re
import subprocess
import sys

KEYS = {"0": "Persson2015", "1": "Persson2013", "2": "TriaxialVoigt"}
PRIMARY = "|".join(KEYS.values())
SETS = r"(?:TN|TS|RF|CO|Notation|[LCHMVBT])"

# Files that name a primary source only in words ("the seed"), with no key
# anywhere in the file to anchor on.
DEFAULT_KEY = {
    "docs/DOMAIN.md": "Persson2015",
}

HEADER = "include/demcontact.h"
SKIP = {"docs/REFERENCES.md", "docs/tools/cite.py"}

NUM = re.compile(r"\b[Ss]eed\s+00([012])\b")
# "the seed's", "The seed" (also across a line break and a comment leader:
# "the\n//!   seed's"), "(seed)", "(seed, ...)", "(seed: 5)", "cf. seed Fig. 7",
# "seed MCC", "Seed rule". Groups: `lead`, the blanks before "the"; `gap`,
# what lies between "the" and "seed" (a line break and leader are kept);
# `own`, a possessive to add.
WORDS = re.compile(
    r"(?P<lead>[ \t]*)\b[Tt]he"
    r"(?P<gap>[ \t]*\n[ \t]*(?:(?://[/!]?|\*)[ \t]*)?|[ \t]+)seed(?:'s)?\b(?!s)"
    r"|(?<=\s\()seed(?=[,)])"
    r"|(?<=[\s(\"])seed(?=: (?:\d|\"|xi\b))"
    r"|(?<=cf\.\s)seed(?=\s+(?:Fig|Table|Eq|sec))"
    r"|\b[Ss]eed(?P<own> (?:MCC|LAC|rule)\b)"
)
SEED_VALUE = re.compile(r"\bSeed value\b")
NOTES = "MODEL" + r"\.md"
PATH = re.compile(r"\.\./shared/" + NOTES)
NAMED = re.compile(NOTES + r"(?=\s+(?:sections?\s+)?" + SETS + r"\b)")
BARE = re.compile(NOTES)
SET_MENTION = re.compile(r"REFERENCES\.md\s+(?:sections?\s+)?(" + SETS + r")\b")
KEY_MENTION = re.compile(r"\b(" + PRIMARY + r")\b")
LEFT = re.compile(r"\.\./shared|\b[Ss]eed\s+00\d")


def nearest(pattern, text, pos):
    """The group of the last match of `pattern` before `pos`, else the first after."""
    before = None
    for m in pattern.finditer(text, 0, pos):
        before = m.group(1)
    if before is not None:
        return before
    m = pattern.search(text, pos)
    return m.group(1) if m else None


def rewrite(path, text, problems):
    ref = "REFERENCES.md" if path.startswith("docs/") else "docs/REFERENCES.md"

    text = NUM.sub(lambda m: KEYS[m.group(1)], text)
    text = SEED_VALUE.sub("Published value", text)

    def words(m):
        key = nearest(KEY_MENTION, text, m.start()) or DEFAULT_KEY.get(path)
        if key is None:
            line = text.count("\n", 0, m.start()) + 1
            problems.append(f"{path}:{line}: no source to name for {m.group(0)!r}")
            return m.group(0)
        if m.group("own") is not None:
            return key + "'s" + m.group("own")
        if m.group(0).endswith("'s"):
            key += "'s"
        gap = m.group("gap")
        if gap is None:
            return key
        if "\n" in gap:
            return gap + key
        return m.group("lead") + key

    # The header is generated from the Rust doc comments: its word forms
    # follow the sources when it is regenerated, not a guess from its order.
    if path != HEADER:
        text = WORDS.sub(words, text)
    text = PATH.sub(ref, text)
    text = NAMED.sub(ref, text)

    def bare(m):
        letter = nearest(SET_MENTION, text, m.start())
        return ref + (" " + letter if letter else "")

    text = BARE.sub(bare, text)

    for m in LEFT.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        problems.append(f"{path}:{line}: unhandled {m.group(0)!r}")
    return text


def main():
    check = "--check" in sys.argv[1:]
    root = subprocess.run(
        ["git", "rev-parse", "--show-toplevel"], check=True, capture_output=True, text=True
    ).stdout.strip()
    os.chdir(root)
    files = subprocess.run(
        ["git", "ls-files", "-z"], check=True, capture_output=True, text=True
    ).stdout.split("\0")
    changed, problems = [], []
    for path in files:
        if not path or path in SKIP or path.startswith("target/") or not os.path.isfile(path):
            continue
        try:
            with open(path, encoding="utf-8", newline="") as f:
                old = f.read()
        except UnicodeDecodeError:
            continue
        new = rewrite(path, old, problems)
        if new != old:
            changed.append(path)
            if not check:
                with open(path, "w", encoding="utf-8", newline="") as f:
                    f.write(new)
    for path in changed:
        print(("would change " if check else "changed ") + path)
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        sys.exit(2)
    if check and changed:
        sys.exit(1)


if __name__ == "__main__":
    main()
