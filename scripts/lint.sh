#!/usr/bin/env bash
# The style and static checks, each failing the script on any finding: clang-format on every
# C++ source, clang-tidy (.clang-tidy's checks) on app/ and core/ against build/'s compile
# commands (on the units changed since it last found them clean), shellcheck on the shell scripts, pyflakes on the Python files, the include order
# of core/'s folders and the links of README.md and docs/. .ci/run runs it.
#   scripts/lint.sh            everything (installs the tools and builds build/ first when missing)
#   scripts/lint.sh --fast     without clang-tidy (seconds)
set -euo pipefail
cd "$(dirname "$0")/.."
fast=0
case "${1:-}" in
  "") ;;
  --fast) fast=1 ;;
  *) echo "usage: scripts/lint.sh [--fast]" >&2; exit 2 ;;
esac
scripts/setup.sh --lint >/dev/null  # the tools, and build/ for its compile commands
status=0
mapfile -t cxx < <(git ls-files '*.cpp' '*.hpp')
echo "lint: clang-format on ${#cxx[@]} C++ files"
clang-format --dry-run -Werror "${cxx[@]}" || status=1
mapfile -t shell < <(git ls-files '*.sh' .ci/run)
echo "lint: shellcheck on ${#shell[@]} scripts"
shellcheck "${shell[@]}" || status=1
mapfile -t python < <(git ls-files '*.py')
echo "lint: pyflakes on ${#python[@]} Python files"
pyflakes3 "${python[@]}" || status=1
echo "lint: the include order of core/'s folders, and the documents' links"
python3 scripts/check_layers.py || status=1
python3 scripts/check_docs_links.py || status=1
if [ "$fast" -eq 0 ]; then
  # clang-tidy (≈ 15 min for every unit on 2 cores) runs only on the units whose input changed:
  # .ci/clang-tidy-clean.txt keeps the key (scripts/clang_tidy_keys.py: clang-tidy's version,
  # .clang-tidy, the flags, the preprocessed text) of each unit it found clean, and a clean run
  # adds the new keys. Commit the file with the change that made them.
  cache=.ci/clang-tidy-clean.txt
  touch "$cache"
  mapfile -t units < <(git ls-files 'app/*.cpp' 'core/*.cpp')
  mapfile -t keys < <(python3 scripts/clang_tidy_keys.py build "${units[@]}")
  todo=()
  for line in "${keys[@]}"; do
    grep -qxF "$line" "$cache" || todo+=("${line#* }")
  done
  echo "lint: clang-tidy on ${#todo[@]} of ${#units[@]} translation units (the others: unchanged since found clean, $cache)"
  if [ ${#todo[@]} -gt 0 ]; then
    # The compile commands are g++'s: clang does not know some of its warning flags.
    if run-clang-tidy -quiet -p build -j "$(nproc)" -extra-arg=-Wno-unknown-warning-option "${todo[@]/#/$PWD/}" \
      >build/clang-tidy.log 2>&1; then
      # Keep the keys of the units that exist now, old and new.
      printf '%s\n' "${keys[@]}" | sort -k2 >"$cache.new"
      mv "$cache.new" "$cache"
    else
      grep -E "(warning|error):" build/clang-tidy.log | sort -u
      status=1
    fi
  fi
fi
[ "$status" -eq 0 ] && echo "lint: clean"
exit "$status"
