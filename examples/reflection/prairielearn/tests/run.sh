#!/bin/sh
# PrairieLearn's external grader runs this in the grader image: the
# student's files are in /grade/student, this folder in /grade/tests, and
# PrairieLearn reads /grade/results/results.json (gradable, score in [0, 1],
# message, tests with points, max_points, message and images).
#
#   GRADE_ROOT  default /grade (a test runs it in a folder of its own)
#   GLSANDBOX   the executable (default: glsandbox on PATH)
set -u
ROOT=${GRADE_ROOT:-/grade}
GLSANDBOX=${GLSANDBOX:-glsandbox}
RESULTS=$ROOT/results
mkdir -p "$RESULTS" || exit 2
OUT=$(mktemp -d) || exit 2
trap 'rm -rf "$OUT"' EXIT

"$GLSANDBOX" grade --reference "$ROOT/tests/solution.lua" --spec "$ROOT/tests/grading.lua" "$ROOT/student" \
  --out "$OUT" --format prairielearn --jobs 1 --timeout 20 --quiet
status=$?

found=""
for f in "$OUT"/*/results.json; do
  [ -f "$f" ] && found=$f
done
if [ "$status" -le 1 ] && [ -n "$found" ]; then
  cp "$found" "$RESULTS/results.json.tmp" && mv "$RESULTS/results.json.tmp" "$RESULTS/results.json" || exit 2
  exit 0
fi

# The grader itself broke: PrairieLearn shows the student this, not a blank.
cat > "$RESULTS/results.json" <<JSON
{
  "gradable": false,
  "score": 0,
  "message": "The grader could not grade this submission (glsandbox exited with status $status). Your instructor can see the log; please tell them.",
  "tests": []
}
JSON
echo "run.sh: glsandbox grade exited with status $status" >&2
exit 1
