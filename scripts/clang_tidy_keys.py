#!/usr/bin/env python3
"""The clang-tidy cache's keys: for each translation unit given, the SHA-256 of what clang-tidy's
verdict on it depends on — the clang-tidy version, .clang-tidy, the unit's compile flags and
its preprocessed text with comments (NOLINT lives there) and without line markers, the checkout's
own path replaced so that every clone of the same commit gets the same keys.

    scripts/clang_tidy_keys.py BUILD_DIR FILE...   prints "KEY FILE" per line (FILE as given)
"""
import hashlib
import json
import os
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main(build, files):
    commands = {os.path.realpath(e["file"]): e for e in json.load(open(os.path.join(build, "compile_commands.json")))}
    version = subprocess.run(["clang-tidy", "--version"], capture_output=True, text=True).stdout
    config = open(os.path.join(ROOT, ".clang-tidy"), encoding="utf-8").read()

    def key(name):
        entry = commands.get(os.path.realpath(os.path.join(ROOT, name)))
        if entry is None:
            return None  # not compiled in this build: never cached
        words = shlex.split(entry["command"])
        if "-o" in words:
            i = words.index("-o")
            del words[i:i + 2]
        words = [w for w in words if w != "-c"]
        flags = " ".join(words[1:]).replace(ROOT, "@ROOT@")
        text = subprocess.run(words + ["-E", "-C", "-P", "-o", "-"], cwd=entry["directory"], capture_output=True,
                              check=True).stdout.replace(ROOT.encode(), b"@ROOT@")
        h = hashlib.sha256()
        for part in (version.encode(), config.encode(), flags.encode(), text):
            h.update(hashlib.sha256(part).digest())
        return h.hexdigest()

    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        for name, k in zip(files, pool.map(key, files)):
            if k is not None:
                print(k, name)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: scripts/clang_tidy_keys.py BUILD_DIR FILE...")
    main(sys.argv[1], sys.argv[2:])
