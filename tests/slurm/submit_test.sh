#!/usr/bin/env bash
# `heliograph submit --slurm` on the real cluster (cluster.sh), against a local `heliograph run`
# of the same directory (make_farm_assets.py): four showroom scenes under two HDRs, a chrome
# sphere, and one scene whose HDR is corrupt.
#   1. submit; the scene task of 'spheres' is killed with scancel mid-run (after its first stage);
#      the publish job then refuses to publish (exit 3) and names the task; `cache verify` passes
#   2. submit again: only the killed scene and the bad one get tasks (every bake but the bad one
#      is cached), the publish job publishes
#   3. OUT equals the local run's byte for byte: every file of every scene (frames, contact
#      sheet, USD layers, IBL textures); environment.json, publish.json and report.json equal but
#      for timings and mtimes (and paths, ran/cached); the bad scene failed alone with the local
#      run's error
#   4. the publish job built nothing but OUT; no stage key was built twice across all tasks (each
#      bake ran once); --status reports the published run
#   submit_test.sh CLUSTER_DIR HELIOGRAPH SOURCE_DIR
set -eu
here=$(cd "$(dirname "$0")" && pwd)
"$here/cluster.sh" check "$1" || exit $?
eval "$("$here/cluster.sh" env "$1")"
. "$here/jobs.sh"
heliograph=$2 src=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
flags="--size 32x32 --frames 2 --cube-size 16"
"$here/make_farm_assets.py" "$src/examples/showroom" "$tmp/assets"

start=$(date +%s.%N)
status=0
"$heliograph" run "$tmp/assets" --out "$tmp/local" --cache "$tmp/local-cache" $flags > /dev/null 2>&1 || status=$?
echo "local run: $(echo "$(date +%s.%N) - $start" | bc) s (exit $status)"
[ $status = 2 ] || fail "the local run exits $status, not 2 (one bad scene)"

jobs_of() { python3 -c 'import json,sys; print(" ".join(json.load(open(sys.argv[1]))["jobs"].values()))' "$1"; }
job() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["jobs"][sys.argv[2]])' "$1" "$2"; }
start=$(date +%s.%N)
"$heliograph" submit "$tmp/assets" --slurm --out "$tmp/farm" --cache "$tmp/shared" $flags --array-max 1 --json > "$tmp/sub1.json"
folder1=$(ls -d "$tmp/shared/submissions"/*)
python3 - "$tmp/sub1.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
tasks = [t for task in m["tasks"] for t in task]
assert tasks == ["beacon", "broken_light", "chrome", "creased_cube", "seed_spheres", "spheres"], tasks
envs = sorted(b["environment"] for b in m["bakes"])
assert envs == ["broken.hdr", "dusk.hdr", "studio.hdr"], envs
assert set(m["jobs"]) == {"bake", "scenes", "publish"}, m["jobs"]
PY
scenes=$(job "$tmp/sub1.json" scenes)
# spheres is task 5: kill it once its log shows a stage that ran (a JSON progress line of
# `run --json`: the run is under way). With --array-max 1 the tasks before it run first, so on a
# loaded machine this can take minutes: wait up to 10 (the test's timeout is what bounds it).
ran='"status":"ran"'
for _ in $(seq 6000); do
    grep -q "$ran" "$folder1/logs/scenes-5.log" 2>/dev/null && break
    sleep 0.1
done
grep -q "$ran" "$folder1/logs/scenes-5.log" || fail "task 5 never started"
scancel "${scenes}_5"
wait_jobs $(jobs_of "$tmp/sub1.json")
[ ! -f "$folder1/results/task-5.json" ] || fail "the killed task wrote a result (killed too late?)"
[ "$(job_state "${scenes}_5")" = CANCELLED ] || fail "task 5: $(job_state "${scenes}_5")"
publish1=$(job "$tmp/sub1.json" publish)
scontrol -o show job "$publish1" | grep -q 'ExitCode=3:0' || fail "publish after a killed task: $(scontrol -o show job "$publish1")"
grep -q "scene task 5: spheres did not finish" "$folder1/logs/publish.log" || fail "publish log: $(cat "$folder1/logs/publish.log")"
[ ! -e "$tmp/farm/report.json" ] || fail "published although a task was killed"
"$heliograph" cache verify --cache "$tmp/shared" > /dev/null || fail "cache verify after scancel"

"$heliograph" submit "$tmp/assets" --slurm --out "$tmp/farm" --cache "$tmp/shared" $flags --json > "$tmp/sub2.json"
python3 - "$tmp/sub2.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
tasks = sorted(t for task in m["tasks"] for t in task)
assert tasks == ["broken_light", "spheres"], tasks
assert [b["environment"] for b in m["bakes"]] == ["broken.hdr"], m["bakes"]
PY
wait_jobs $(jobs_of "$tmp/sub2.json")
echo "farm (two submissions, one task killed): $(echo "$(date +%s.%N) - $start" | bc) s"
folder2=$(ls -d "$tmp/shared/submissions"/* | grep -v "^$folder1\$")
publish2=$(job "$tmp/sub2.json" publish)
scontrol -o show job "$publish2" | grep -q 'ExitCode=2:0' || fail "publish: $(scontrol -o show job "$publish2")"

# Byte for byte: every file the local run published.
[ "$(cd "$tmp/local" && find . -type f ! -name report.json ! -name index.html | sort)" = \
  "$(cd "$tmp/farm" && find . -type f ! -name report.json ! -name index.html | sort)" ] ||
    fail "the farm published other files: $(diff <(cd "$tmp/local" && find . -type f | sort) <(cd "$tmp/farm" && find . -type f | sort))"
# Two records of a run differ between any two runs, farm or not, and are compared without what
# does: ibl/environment.json records how long its bake took (bake_wall_ms, gpu_ms, ...; two caches
# bake twice), publish.json each file's mtime (and environment.json's hash, compared above).
same_but_timings() {
    python3 - "$1" "$2" <<'PY'
import json, sys
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if not k.endswith("_ms") and k != "mtime_ns"
                and not k.endswith("environment.json")}
    return [strip(x) for x in v] if isinstance(v, list) else v
a, b = (strip(json.load(open(p))) for p in sys.argv[1:])
sys.exit(a != b)
PY
}
n=0
for f in $(cd "$tmp/local" && find . -type f ! -name report.json ! -name index.html | sort); do
    case $(basename "$f") in
    environment.json | publish.json)
        same_but_timings "$tmp/local/$f" "$tmp/farm/$f" || fail "$f differs from the local run's (timings aside)" ;;
    *) cmp -s "$tmp/local/$f" "$tmp/farm/$f" || fail "$f differs from the local run's" ;;
    esac
    n=$((n + 1))
done
python3 - "$tmp/local/report.json" "$tmp/farm/report.json" "$folder1" "$folder2" <<'PY'
import collections, glob, json, os, sys
local, farm = (json.load(open(p)) for p in sys.argv[1:3])
def same(r):  # what a report says about the work, not how long or where it ran
    scenes = [{k: v for k, v in s.items() if k != "output"} for s in r["scenes"]]
    stages = sorted((s["stage"], s.get("key", ""), s.get("scene", ""), tuple(s.get("scenes", [])),
                     s["status"] == "failed", s.get("reason", "") if s["status"] == "left-out" else "")
                    for s in r["stages"])
    summary = {k: r["summary"][k] for k in ("scenes", "scenes_ok", "scenes_failed", "left_out", "failed")}
    return scenes, stages, summary, r["settings"], r["not_scenes"]
for a, b, what in zip(same(local), same(farm), ("scenes", "stages", "summary", "settings", "not_scenes")):
    assert a == b, "report.json %s differ:\n%s\n%s" % (what, a, b)
# The publish job did no task's work: everything but Publish (and LightProbe, never kept) was cached.
built = [(s["stage"], s.get("scene", s.get("scenes"))) for s in farm["stages"]
         if s["status"] == "ran" and s["stage"] not in ("Publish", "LightProbe")]
assert not built, "the publish job built %s" % built
failed = [s for s in farm["scenes"] if s["status"] != "ok"]
assert [s["stem"] for s in failed] == ["broken_light"], failed
# Nothing built twice: each key ran in one task at most (LightProbe is not kept; Publish is OUT's).
ran = collections.Counter()
for folder in sys.argv[3:]:
    for f in glob.glob(os.path.join(folder, "results", "*.json")):
        for s in json.load(open(f))["stages"]:
            if s["status"] == "ran" and s["stage"] not in ("LightProbe", "Publish"):
                ran[s["key"]] += 1
dup = {k: n for k, n in ran.items() if n > 1}
assert not dup, "keys built twice: %s" % dup
PY
"$heliograph" submit --status "$publish2" --cache "$tmp/shared" > "$tmp/status.txt"
grep -q "published: 5 of 6 scenes ok, 1 failed" "$tmp/status.txt" || fail "status: $(cat "$tmp/status.txt")"
echo "ok: $n files equal the local run's"
