#!/usr/bin/env bash
# docs/architecture.md and the README true of the tree: the library table's "where it may be
# used" as the includes have it, and the digest count as the recorded file has it.
# Usage: architecture_claims_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
status=0
fail() { echo "$1"; status=1; }
# Files that include a library's headers, other than those the table allows.
only() {
  local what="$1" pattern="$2" allowed="$3" found
  found=$(grep -rlE "#include <$pattern" lib apps vtkmodule --include='*.h' --include='*.cpp' |
          grep -vE "$allowed" || true)
  [ -z "$found" ] || fail "docs/architecture.md: $what is included outside its files: $(echo $found)"
}
only "Embree" "embree3/" '^lib/imphoton/geometry/embree_scene\.cpp$'
only "OpenEXR" "(OpenEXR/|Imf)" '^lib/imphoton/io/exr\.cpp$'
only "GeographicLib" "GeographicLib/" '^lib/imphoton/sky/site_frame\.cpp$'
only "OpenCV (in a header)" "opencv2/" '\.cpp$'
only "nlohmann-json (in a header outside scenefile/)" "nlohmann/" '(\.cpp$|^lib/imphoton/scenefile/)'
only "VTK (in libimphoton)" "vtk" '^(apps|vtkmodule)/'
# The digest count, as the docs state it.
digests=$(grep -vc '^#' tests/baselines/image_digests.tsv)
for doc in docs/architecture.md README.md; do
  grep -qE "(renders|list of) $digests$|(renders|list of) $digests " "$doc" ||
    fail "$doc: does not state the $digests recorded digests (tests/baselines/image_digests.tsv)"
done
[ $status = 0 ] && echo "architecture claims hold: $digests digests"
exit $status
