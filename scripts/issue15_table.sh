#!/usr/bin/env bash
# Issue 15's table ("Navigation that stays right, and honest, on dives it was not tuned to"),
# rerun in one go on data held out from development, written to docs/benchmarks-issue15.md:
#   - dives with entry + exit fixes (family standard) and in field conditions (family field):
#     `divenav evaluate` on seeds $FIRST_SEED.. (never used while tuning; development used seeds
#     1–16 and, for the modes, 1–100), grades phone and mems-good, with and without current;
#   - motion-mode sample accuracy: `divenav modes-benchmark` on seeds 301–306 (held out), families
#     standard and kick-glide, phone grade;
#   - BROAD orientation: the smoother on the six trials in ../shared, leave one trial out
#     (scripts/broad_leave_one_out.sh: each trial scored with the settings chosen on the other
#     five; the only real trials with truth the project has; the independent figure is on 16
#     others);
#   - foot loops: `divenav process --platform foot` on the two x-io gait walks (closure % of path);
#   - whole `process` of the 2-hour 100 Hz dive: wall time and peak memory (/usr/bin/time).
# Each row names its command; the details are in benchmarks-field.md, benchmarks.md and
# benchmarks-attitude.md.
#   scripts/issue15_table.sh     (Release build in build/; SEEDS, FIRST_SEED, DURATION_S, OUT_MD,
#                                 WORK override; takes 15–30 minutes on the 2-core VM)
source "$(dirname "$0")/common.sh"
SEEDS=${SEEDS:-4}
FIRST_SEED=${FIRST_SEED:-3001}
DURATION_S=${DURATION_S:-2400}
OUT_MD=${OUT_MD:-docs/benchmarks-issue15.md}
WORK=${WORK:-build/issue15_table}
require_divenav
mkdir -p "$WORK"
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$(git status --porcelain --untracked-files=no 2>/dev/null | grep -q . && echo " (with uncommitted changes)" || true)

evaluate_cmd() {
  echo "$DIVENAV evaluate --family $1 --seeds $SEEDS --first-seed $FIRST_SEED --duration $DURATION_S --grades phone,mems-good --quiet"
}
for family in standard field; do
  echo "issue15_table.sh: evaluate --family $family" >&2
  $(evaluate_cmd "$family") --out "$WORK/evaluate_$family.md" >/dev/null
done
for family in standard kick-glide; do
  echo "issue15_table.sh: modes-benchmark --family $family" >&2
  "$DIVENAV" modes-benchmark --family "$family" --grade phone --seeds 301-306 \
    >"$WORK/modes_$family.txt"
done

broad_done=0
if shared_present "$SHARED/broad" "BROAD row left out"; then
  echo "issue15_table.sh: BROAD, leave one trial out" >&2
  OUT="$WORK/broad_loto" scripts/broad_leave_one_out.sh >"$WORK/broad_loto.md"
  broad_done=1
fi
foot_done=0
if shared_present "$SHARED/xio" "foot row left out"; then
  echo "issue15_table.sh: foot walks" >&2
  for walk in short long; do
    "$DIVENAV" process "$SHARED/xio/gait_${walk}_walk.csv.gz" --platform foot \
      --out "$WORK/foot_$walk" 2>/dev/null >"$WORK/foot_$walk.txt"
  done
  foot_done=1
fi
echo "issue15_table.sh: the 2-hour dive" >&2
long_dive "$WORK/long_dive"
/usr/bin/time -v "$DIVENAV" process "$WORK/long_dive/log.csv" --out "$WORK/long_out" --quiet \
  2>"$WORK/long_time.txt"

python3 - "$WORK" "$OUT_MD" "$commit$dirty" "$broad_done" "$foot_done" \
  "$(evaluate_cmd standard)" "$(evaluate_cmd field)" "$DIVENAV" <<'EOF'
import csv, re, sys
work, out_md, commit, broad_done, foot_done, cmd_standard, cmd_field, divenav = sys.argv[1:]

def evaluate_rows(path):
    """The markdown rows of `divenav evaluate --out`, as dicts keyed by the header."""
    lines = [l for l in open(path) if l.startswith('|')]
    header = [c.strip() for c in lines[0].strip('|\n').split('|')]
    return [dict(zip(header, (c.strip() for c in l.strip('|\n').split('|')))) for l in lines[2:]]

def fixes_rows(path):
    rows = [r for r in evaluate_rows(path) if r['fixes'] == 'entry + exit']
    rms = [float(r['RMS error % of distance (mean / worst)'].split('/')[0]) for r in rows]
    worst = [float(r['RMS error % of distance (mean / worst)'].split('/')[1]) for r in rows]
    cover = [float(r['95% ellipse coverage'].rstrip(' %')) / 100 for r in rows]
    heading = [float(r['heading RMS °']) for r in rows]
    n = sum(int(r['dives']) for r in rows)
    mean = lambda v: sum(v) / len(v)
    return n, mean(rms), max(worst), min(cover), max(cover), mean(heading), max(heading)

def modes(path):
    text = open(path).read()
    return float(re.search(r'sample accuracy: ([0-9.]+)%', text).group(1))

table = []
n, rms, worst, c_lo, c_hi, h_mean, h_max = fixes_rows(f'{work}/evaluate_standard.md')
table.append(('dives with entry + exit fixes, horizontal RMS error, % of distance '
              f'({n} dives: phone and mems-good, with and without current)', '2.67 % (0.77–6.9)',
              f'**{rms:.2f} %** (worst {worst:.2f})', '≤ 1.5 %', cmd_standard))
table.append(('their 95 % ellipse coverage (range over the rows)', '0.78 (0.54–1.0)',
              f'**{c_lo:.2f}–{c_hi:.2f}**', '0.90–0.98', 'same'))
table.append(('heading RMSE', 'about 4° (1.2–4.4)', f'**{h_mean:.1f}°** (worst {h_max:.1f}°)',
              '≤ 1.5°', 'same'))
standard_acc, kick_glide_acc = modes(f'{work}/modes_standard.txt'), modes(f'{work}/modes_kick-glide.txt')
table.append(('motion-mode sample accuracy (phone, seeds 301–306)', '0.907',
              f'**{standard_acc / 100:.3f}** standard, **{kick_glide_acc / 100:.3f}** kick-glide',
              '≥ 0.95', f'{divenav} modes-benchmark --family F --grade phone --seeds 301-306'))
n, rms, worst, c_lo, c_hi, h_mean, h_max = fixes_rows(f'{work}/evaluate_field.md')
table.append((f'field conditions ({n} dives): RMS error / coverage / heading RMSE',
              '5.4 % (worst 7.9 %) / 0.27 / 13°',
              f'**{rms:.2f} %** (worst {worst:.2f}) / **{c_lo:.2f}–{c_hi:.2f}** / **{h_mean:.1f}°**',
              '≤ 2.5 % / 0.85–0.99 / ≤ 3°', cmd_field))
if broad_done == '1':
    rows = list(csv.DictReader(open(f'{work}/broad_loto/held_out.csv')))
    def group_mean(key, undisturbed):
        values = [float(r[key]) for r in rows if ('undisturbed' in r['trial']) == undisturbed]
        return sum(values) / len(values), len(values)
    (und, n_und), (dis, n_dis) = group_mean('held_out_deg', True), group_mean('held_out_deg', False)
    (und_d, _), (dis_d, _) = group_mean('defaults_deg', True), group_mean('defaults_deg', False)
    table.append(('BROAD orientation, total RMSE, smoother, the six trials in ../shared, each with '
                  'the settings chosen on the other five (leave one trial out)',
                  '1.93° on 16 other trials (undisturbed 1.38, disturbed 2.47)',
                  f'**{und:.2f}°** undisturbed ({n_und}), **{dis:.2f}°** disturbed ({n_dis}); '
                  f'defaults {und_d:.2f}° / {dis_d:.2f}°', '≤ 1.5°',
                  'scripts/broad_leave_one_out.sh'))
if foot_done == '1':
    closure = {}
    for walk in ('short', 'long'):
        text = open(f'{work}/foot_{walk}.txt').read()
        closure[walk] = float(re.search(r'3-D \(([0-9.]+) % of path\)', text).group(1))
    table.append(('foot loops, closure % of path', 'short 1.10 % (reference 0.33 %), long 0.40 % '
                  '(reference 0.70 %)', f"short **{closure['short']:.2f} %**, long "
                  f"**{closure['long']:.2f} %**", 'both ≤ 0.3 %',
                  f'{divenav} process gait_WALK_walk.csv.gz --platform foot'))
timing = open(f'{work}/long_time.txt').read()
wall = re.search(r'Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)', timing).group(1)
seconds = sum(float(p) * 60 ** i for i, p in enumerate(reversed(wall.split(':'))))
rss_mb = int(re.search(r'Maximum resident set size \(kbytes\): (\d+)', timing).group(1)) / 1024
table.append(('whole `process` of the 2-hour 100 Hz log (parse + process + write)',
              '5.6 s wall, 564 MB peak', f'**{seconds:.2f} s** wall, **{rss_mb:.0f} MB** peak',
              '≤ 2 s, ≤ 500 MB', f'/usr/bin/time -v {divenav} process log.csv --out OUT --quiet'))

with open(out_md, 'w') as out:
    out.write('# Issue 15\'s table, rerun on held-out data\n\n')
    out.write(f'Written by `scripts/issue15_table.sh` (commit `{commit}`); rerun it to check. '
              'The machine is the shared 2-core VM, so the time row depends on its load.\n\n')
    out.write('| measure | independent (issue 15) | now | aim | command |\n|---|---|---|---|---|\n')
    for row in table:
        out.write('| ' + ' | '.join(row[:4]) + f' | `{row[4]}` |\n' if row[4] != 'same'
                  else '| ' + ' | '.join(row[:4]) + ' | same |\n')
print(open(out_md).read())
EOF
