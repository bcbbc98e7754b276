#!/usr/bin/env bash
# The learned mode classifier against the rules on held-out data (docs/benchmarks.md, "Learned
# classifier"): `divenav modes-benchmark --classifier rules|learned` on seeds 301-306 of every
# family and both grades. The forest (scripts/train_mode_forest.sh) saw standard, kick-glide and
# drag on seeds 1-12 only; field, drag-field, slow-kick, askew, varying, gaps and anomaly are
# families it never saw. Prints a Markdown table: accuracy, glide recall, rest read as glide,
# kick count error, for rules and learned.
#   scripts/modes_classifier_table.sh   (Release build in build/; SEEDS, FAMILIES, GRADES,
#                                        MODEL override; about 10 minutes on the 2-core VM)
source "$(dirname "$0")/common.sh"
SEEDS=${SEEDS:-301-306}
FAMILIES=${FAMILIES:-standard kick-glide drag field drag-field slow-kick}
GRADES=${GRADES:-phone mems-good}
MODEL=${MODEL:-}
require_divenav

# figures FAMILY GRADE CLASSIFIER: "accuracy | glide recall | rest->glide | kick error"
figures() {
  local model_option=()
  [ "$3" = learned ] && [ -n "$MODEL" ] && model_option=(--model "$MODEL")
  "$DIVENAV" modes-benchmark --family "$1" --grade "$2" --seeds "$SEEDS" --classifier "$3" \
    "${model_option[@]}" | awk -F'|' '
      /^\| rest \|/  { rest_glide = $6 }
      /^\| glide \|/ { glide = $6 }
      /^sample accuracy/ { split($0, a, ": "); split(a[2], b, " "); accuracy = b[1] }
      /count error/ { split($0, a, "count error "); split(a[2], b, " "); kicks = b[1] }
      END { gsub(/ /, "", rest_glide); gsub(/ /, "", glide)
            printf "%s | %s | %s | %s", accuracy, glide, rest_glide, kicks }'
}

echo "| family, grade | trained on | accuracy rules / learned | glide recall rules / learned | rest → glide rules / learned | kick count error rules / learned |"
echo "|---|---|---|---|---|---|"
for family in $FAMILIES; do
  case "$family" in standard | kick-glide | drag) trained="family (other seeds)" ;; *) trained="no" ;; esac
  for grade in $GRADES; do
    echo "modes_classifier_table.sh: $family $grade" >&2
    IFS='|' read -r ra rg rr rk <<<"$(figures "$family" "$grade" rules)"
    IFS='|' read -r la lg lr lk <<<"$(figures "$family" "$grade" learned)"
    echo "| $family, $grade | $trained | ${ra// /} / ${la// /} | ${rg// /} / ${lg// /} | ${rr// /} / ${lr// /} | ${rk// /} / ${lk// /} |"
  done
done
