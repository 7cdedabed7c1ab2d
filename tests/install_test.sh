#!/usr/bin/env bash
# make install into a temporary prefix, then use it as a user would: a CMake project of its
# own finds the package (find_package(stsopt)) and solves with the library; the installed CLI
# solves the same move to the same objective; the installed Python module imports.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR PYTHON
set -euo pipefail
build=$1 source=$2 python=$3
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S "$source/tests/consumer" -B "$prefix/consumer-build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$prefix/consumer-build" >/dev/null
from_library=$("$prefix/consumer-build/consumer")
"$prefix/bin/stsopt" solve paper --phases spatial --intervals 20 --alpha 0.5 --no-figures \
  --no-verify --quiet --out "$prefix/cli"
from_cli=$("$python" -c "import json,sys; print('%.17g' % json.load(open(sys.argv[1]))['objective'])" \
  "$prefix/cli/solution.json")
echo "library $from_library, CLI $from_cli"
[[ "$from_library" == "$from_cli" ]]
if [[ -d "$prefix/lib/python3/dist-packages" ]]; then
  PYTHONPATH="$prefix/lib/python3/dist-packages" "$python" -c \
    "import stsopt; assert 'paper' in stsopt.builtin_scenarios(); print('python module', stsopt.__file__)"
fi
