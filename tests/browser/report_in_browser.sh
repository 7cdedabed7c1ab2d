#!/usr/bin/env bash
# ctest's report_in_browser (tests/CMakeLists.txt): writes a short sweep (whose report.html
# pareto writes itself), reports its alpha-0.50/ folder as a solve's and a small bay plan, and
# checks each page in headless Chromium (report_in_browser.py). The screenshots stay in
# BUILD/test-artifacts/ (README, "Report").
# usage: report_in_browser.sh STSOPT_BINARY SOURCE_DIR BUILD_DIR PYTHON
set -euo pipefail
stsopt=$1 source_dir=$2 build_dir=$3 python=$4
artifacts=$build_dir/test-artifacts
work=$build_dir/test-artifacts/report-work
rm -rf "$work"
mkdir -p "$work"

missing=()
command -v chromium >/dev/null 2>&1 || missing+=(chromium)
command -v chromedriver >/dev/null 2>&1 || missing+=(chromium-driver)
"$python" -c "import selenium" 2>/dev/null || missing+=("python3-selenium (for $python)")
if ((${#missing[@]} > 0)); then
  message="missing: ${missing[*]} (Debian packages, which scripts/install-deps.sh installs)"
  if [[ -n "${CI:-}" ]]; then
    echo "FAILED: $message; CI must run this test"
    exit 1
  fi
  echo "SKIPPED: $message"
  exit 77
fi

"$stsopt" pareto paper --alphas 0.1:0.2:0.9 --jobs 2 --out "$work/pareto" --no-figures --quiet
"$stsopt" report "$work/pareto/alpha-0.50" --out "$work/pareto/alpha-0.50/report.html" --quiet
"$stsopt" plan "$source_dir/tests/data/small_bay.json" --out "$work/plan" --no-figures --quiet

"$python" "$source_dir/tests/browser/report_in_browser.py" \
  "$work/pareto=$artifacts/report.png" \
  "$work/pareto/alpha-0.50=$artifacts/report-solve.png" \
  "$work/plan=$artifacts/report-plan.png"
