#!/usr/bin/env bash
# The incremental release build after an edit of a model file, for rajdhani37_flex and, in the
# same run, for rajdhani37 (the baseline): each edit changes one parameter's default, so the
# generator runs on models/ again and the changed model's module is compiled again. Each model is
# edited and restored three times; the times are of `cargo build --release`, after one build
# that brings the tree up to date. Run with `bash benches/incremental_build.sh`; the files are
# restored however it ends.
set -euo pipefail
cd "$(dirname "$0")/.."
flex=models/rajdhani37_flex.lag
rigid=models/rajdhani37.lag
cp "$flex" "$flex.orig"
cp "$rigid" "$rigid.orig"
restore() {
    mv -f "$flex.orig" "$flex"
    mv -f "$rigid.orig" "$rigid"
}
trap restore EXIT

cargo build --release --quiet 2>/dev/null
build() {
    local start end
    start=$(date +%s.%N)
    cargo build --release --quiet 2>/dev/null
    end=$(date +%s.%N)
    echo "$end - $start" | bc
}
# One parameter's default changed and changed back: two builds per round.
measure() {
    local file=$1 from=$2 to=$3 times=()
    for _ in 1 2 3; do
        sed -i "s/^$from/$to/" "$file"
        times+=("$(build)")
        sed -i "s/^$to/$from/" "$file"
        times+=("$(build)")
    done
    printf '%s\n' "${times[@]}" | sort -n | awk -v name="$file" '
        { t[NR] = $1 } END { printf "%-28s min %5.2f s, median %5.2f s, max %5.2f s (%d builds)\n", name, t[1], (t[int((NR+1)/2)] + t[int(NR/2)+1])/2, t[NR], NR }'
}
measure "$flex" "param f_bend1 = 10 Hz " "param f_bend1 = 10.5 Hz "
measure "$rigid" "param m_b = 400 kg " "param m_b = 401 kg "
