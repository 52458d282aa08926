#!/usr/bin/env bash
# Table 4 of the paper in Markdown from results/paper/ (see scripts/table.sh).
exec "$(dirname "$0")/table.sh" 4
