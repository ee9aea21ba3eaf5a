#!/usr/bin/env bash
# Every detection set in ../shared/data, every method asked for, one combined table (markdown on
# stdout; each run's JSON in $OUT). Rates at IoU 0.3 on the boxed sets; on the one-face photo
# sets (LFW known, Yale B crops, AT&T), the share of images with a box on the image's centre.
#
#   scripts/eval-detection.sh [-m "fused hog haar dnn"] [-c CONFIG.json] [-d SSD.pb] [-o OUT]
# dnn runs only with -d (OpenCV's SSD, e.g. ../shared/data/models/opencv_dnn_ssd_face/*.pb).
set -euo pipefail
cd "$(dirname "$0")/.."
methods="fused hog haar"
config=() dnn=() out=$(mktemp -d)
while getopts "m:c:d:o:" opt; do
  case $opt in
    m) methods=$OPTARG ;;
    c) config=(--config "$OPTARG") ;;
    d) dnn=(--dnn-model "$OPTARG") ;;
    o) out=$OPTARG; mkdir -p "$out" ;;
    *) echo "usage: $0 [-m METHODS] [-c CONFIG] [-d SSD.pb] [-o OUT]" >&2; exit 2 ;;
  esac
done
data=${MINDER_SHARED_DATA:-../shared/data}
eval=${MINDER_EVAL:-build/bin/minder-eval}
[[ -d $data/detection ]] || { echo "no evaluation data at $data (set MINDER_SHARED_DATA)" >&2; exit 2; }
declare -A boxed=([wider_val_subset]="--images $data/detection/wider_val_subset/images --gt $data/detection/wider_val_subset/gt_boxes.csv"
                  [dlib_faces]="--images $data/detection/dlib_faces --gt $data/detection/dlib_faces/gt_boxes.csv --listed-only")
declare -A centred=([lfw_known]=$data/recognition/lfw_open_set/known [yaleb_crops]=$data/recognition/yaleb_cropped_b01-b10
                    [att_crops]=$data/recognition/att_faces)
echo "| set | method | faces | found | rate | false | false/face | ms per 640x480 (CPU) |"
echo "|---|---|---|---|---|---|---|---|"
for m in $methods; do
  [[ $m == dnn && ${#dnn[@]} -eq 0 ]] && continue
  for set in wider_val_subset dlib_faces; do
    # shellcheck disable=SC2086
    "$eval" detection ${boxed[$set]} --method "$m" "${config[@]}" "${dnn[@]}" 2>/dev/null >"$out/$set.$m.json"
    jq -r --arg s "$set" '"| \($s) | \(.method) | \(.faces) | \(.detected) | \(.detection_rate*1000|round/1000) | \(.false_positives) | \(.error_rate*1000|round/1000) | \(.ms_on_640x480*10|round/10) |"' "$out/$set.$m.json"
  done
  for set in lfw_known yaleb_crops att_crops; do
    "$eval" detection --images "${centred[$set]}" --centred-face --method "$m" "${config[@]}" "${dnn[@]}" 2>/dev/null >"$out/$set.$m.json"
    jq -r --arg s "$set" '"| \($s) | \(.method) | \(.images) | \(.with_centred_face) | \(.centred_rate*1000|round/1000) | \(.other_boxes) | | |"' "$out/$set.$m.json"
  done
done
echo "JSON per run: $out" >&2
