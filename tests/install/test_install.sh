#!/usr/bin/env bash
# An installed zbuf runs its conformance suite and golden images from its prefix: install the
# build into a temporary prefix, check that zbuf reports the installed data folder (not the
# source tree), and run `zbuf conform --filter 'fill/*'` and `zbuf golden` from there.
# Usage: test_install.sh BUILD_DIR
set -euo pipefail
build=$1
prefix=$(mktemp -d "${TMPDIR:-/tmp}/zbuf-install.XXXXXX")
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > "$prefix/install.log"
zbuf="$prefix/bin/zbuf"
test -x "$zbuf"
test -f "$prefix/share/zbuf/examples/table.sc"
test -f "$prefix/share/zbuf/golden/manifest.json"
test -f "$prefix/share/zbuf/suites/bundled/suite.json"
test -f "$prefix/share/doc/zbuf/README.md"
version=$("$zbuf" --version)
echo "$version"
[[ $version == *"data: $prefix/share/zbuf"* ]] || { echo "installed zbuf does not use its prefix's data" >&2; exit 1; }
# The modules (OpenImageIO, the reference) from the prefix, not from the build tree.
# (A sanitizer build links them in: "modules: linked in".)
[[ $version == *"modules: $prefix/"*"/zbuf;"* || $version == *"modules: linked in;"* ]] ||
  { echo "installed zbuf does not use its prefix's modules" >&2; exit 1; }
# Foreign files through the installed import helper (renderer/scene/assimp_sandbox.h).
[[ $version == *"importer: $prefix/"*"/zbuf/zbuf-import)"* ]] ||
  { echo "installed zbuf does not use its prefix's import helper" >&2; exit 1; }
"$zbuf" info "$prefix/share/zbuf/examples/arm.gltf" | grep -q '^objects: 9$'
cd "$prefix"
"$zbuf" golden
if "$zbuf" conform --help > /dev/null 2>&1; then
  "$zbuf" conform --filter 'fill/*' --out "$prefix/conform"
  test -f "$prefix/conform/results.json"
else
  echo "zbuf was built without OSMesa: conform skipped"
fi
