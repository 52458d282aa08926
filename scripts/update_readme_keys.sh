#!/usr/bin/env bash
# Regenerates the config key reference in README.md from `otec-crl config --keys`
# (a test fails while the two differ).
set -euo pipefail
cd "$(dirname "$0")/.."
keys=$(build/otec-crl config --keys)
python3 - "$keys" <<'PY'
import re, sys
readme = open("README.md").read()
begin = readme.index("<!-- keys:begin")
begin = readme.index("\n", begin) + 1
end = readme.index("<!-- keys:end -->")
open("README.md", "w").write(readme[:begin] + sys.argv[1] + "\n" + readme[end:])
PY
