#!/usr/bin/python3
"""Carry the N = 300 benchmark growths' numbers into the docs after a session.

Run from the repository root once the growths have stopped and their pieces
lines are written:

    results/growth_benchmark_runs/update_n300_numbers.py '2026-12-22 02:35' '2026-12-22'

The arguments are the label of the cost model's history row and the dates
of the sessions on the latest host. The script
- reruns the cost model into results/growth_benchmark_runs/cost_model/N300.txt,
  with the command as its first line;
- regenerates, in results/growth_benchmark.md, the pieces tables
  (scripts/growth_pieces.py) and the ETA backtest table
  (scripts/eta_backtest.py), and rewrites the numbers taken from them and
  from the cost model: the Summary, the N = 300 section, the cost-model
  section (it adds a row to the history table), the ranges of the backtest,
  "Collisions that run to the full 5e-4 s", the speed-up over the reference
  code, the Summary's date (the label's), and the latest host's row of
  "Hosts" (its sessions, which are DATES, its collisions and its pace);
- rewrites the same numbers in README.md: "extrapolated from growths to
  N = ..", the cluster budget, and the ETA ranges.
It finds the old numbers by pattern, so it runs on the text as the last
session left it. A pattern that no longer matches stops it (assert) before
any doc is written.

Seed 1 may be in progress or finished. Once finished (its checkpoint gone,
its finished file in its place) the numbers are written in the finished
form: the CPU time it took, "Finished at N = 300", the model against the
measured time, and the N = 300 section's heading and account of the runs
(when it finished: the end of its last piece). Seed 2, after seed 1, the
same: its CPU time, the N = 300 section's heading (no longer "in
progress") and seed 2's account of its runs, and the commands that read
its file name the finished one. A seed 2 finished while seed 1 is not
stops it: that text is not written.

The Summary's last "(DATES, seed 1 from A to B, seed 2 from C to D)" clause
gets the new dates and ends. A new host needs, written once by hand, its
clause there (with its start Ns as both ends) and its row in "Hosts" (the
row's name up to " (" must occur in the pieces' notes). After the run,
check `git diff`, and check the prose that the script prints as "by hand".
"""
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, 'scripts')
from growth_pieces import read_pieces  # noqa: E402 (the scripts folder, from the repository root)

label, sessions = sys.argv[1], sys.argv[2]
R = 'results/growth_benchmark_runs'
K = f'{R}/partial/kinetic'


def growth(k):
    """Seed k's N = 300 growth: its checkpoint while it runs, the finished file once it is done."""
    path = f'{K}/N300_seed{k}.txt'
    return path + '.partial' if os.path.exists(path + '.partial') else path


def pieces(k):
    return subprocess.run(['/usr/bin/python3', 'scripts/growth_pieces.py', growth(k)],
                          capture_output=True, text=True, check=True).stdout.strip()


FIN = {k: not growth(k).endswith('.partial') for k in (1, 2)}
if FIN[2] and not FIN[1]:
    sys.exit("update_n300_numbers: seed 2 has finished before seed 1; the docs' text for that is not written "
             "(this script knows seed 1 in progress or finished, and seed 2 in progress or, after seed 1, finished)")
F = [growth(1), growth(2), f'{R}/kinetic_N100/N100_seed3.txt']
eta = subprocess.run(['/usr/bin/python3', 'scripts/eta_backtest.py', *F, '--at', '10', '20', '30', '50', '80', '100'],
                     capture_output=True, text=True, check=True).stdout
P = {k: pieces(k) for k in (1, 2)}
# the rows of each pieces table, one per piece, split into cells
ROWS = {k: [l.split('|') for l in P[k].splitlines() if l.startswith('| 20')] for k in (1, 2)}
XEON = 7.9e6  # the Xeon's growth pace ("Hosts")
V = {}
for k in (1, 2):
    t = P[k]
    row = [l for l in t.splitlines() if l.startswith('| **all pieces**')][0].split('|')
    V[f'st{k}'] = row[6].strip().split()[0]
    V[f'cap{k}'] = int(row[7])
    V[f'tsim{k}'] = row[8].strip()
    V[f'rate{k}'] = row[11].strip()
    if FIN[k]:
        m = re.search(r'Finished at N = (\d+): (\d+) s of CPU \(([\d.]+) days\)', t)
        assert m, f"seed {k}'s file is the finished one, but its pieces do not end at its N"
        V[f'n{k}'], V[f'cpu{k}'], V[f'tot{k}'] = m.groups()
    else:
        m = re.search(r'At N = (\d+): (\d+) s of CPU.*?the (\d+) collisions? to N = 300 needs? \d+ s \(([\d.]+) days\): '
                      r'([\d.]+) days', t)
        V[f'n{k}'], V[f'cpu{k}'], V[f'left{k}_n'], V[f'left{k}_d'], V[f'tot{k}'] = m.groups()
    V.setdefault('tsims', []).extend(float(c[8]) for c in ROWS[k])
n1, n2 = int(V['n1']), int(V['n2'])
cm = subprocess.run(['/usr/bin/python3', 'scripts/growth_cost_model.py', '--N', '300', *F],
                    capture_output=True, text=True, check=True).stdout
cm = (f"# scripts/growth_cost_model.py --N 300 {' '.join(F)} ({label} UTC: seed 1 {'finished at' if FIN[1] else 'at'} "
      f"N = {n1}, seed 2 {'finished at' if FIN[2] else 'at'} N = {n2})\n" + cm)
# seed 2 with collision 137 (1722 s on the AVX2 host at 2.27e6/s) at 1.0e7/s
d2 = json.load(open(growth(2) + '.json'))
spheres = sum(c['index'] + 1 for c in d2['collisions'] if c['index'] >= 100)
cpu_over = float([l for l in P[2].splitlines() if l.startswith('| **all pieces**')][0].split('|')[3])
V['rate2b'] = f"{(cpu_over - 1722 * (1 - 0.227)) / spheres:.2f}"
left2 = sum(k + 1 for k in range(n2, 300))
V['tot2lo'] = f"{(int(V['cpu2']) - 1722 * (1 - 0.227) + float(V['rate2b']) * left2) / 86400:.2f}"
V['tot2hi'] = V['tot2']
if not FIN[2]:  # finished, tot2 is the time it took; in progress, the two extrapolations
    V['tot2'] = f"~{V['tot2lo']}-{V['tot2hi']}"
qv = float(re.search(r'past that ([\d.e+-]+) s', cm).group(1))
V['q'] = f"{qv:.2e}".replace('e-04', 'e-4')
rows = {}
for l in cm.splitlines():
    # a finished growth's last column is the model's cost for its own radii
    m = re.match(r'\S*N300_seed(\d)\.txt(?:\.partial)?\s+\d+\s+(\d+)\s+\S+\s+([\d.]+)\s+(\d+)%(?:\s+\d+\s+\(([\d.]+)\))?', l)
    if m:
        k, cpu, ratio, pct, model = m.groups()
        assert model, f"no model cost in the cost model's line of seed {k}"
        rows[int(k)] = ratio, pct, model
V['ratio1'], V['pct1'], V['model1'] = rows[1]
V['ratio2'], V['pct2'], V['model2'] = rows[2]
m = re.search(r'mean (\d+) s \(([\d.]+) days\), 10/50/90%: (\d+) / \d+ / (\d+) s', cm)
V['rnd_s'], V['rnd_d'] = m.group(1), m.group(2)
V['p10'], V['p90'] = f"{int(m.group(3)) / 86400:.2f}", f"{int(m.group(4)) / 86400:.2f}"
V['cv'] = f"{float(re.search(r'std/mean ([0-9.]+)', cm).group(1)):.2f}"
V['p10r'], V['p90r'] = f"{int(m.group(3)) / 86400:.1f}", f"{int(m.group(4)) / 86400:.1f}"
print(V)

p = 'results/growth_benchmark.md'
s = open(p).read()


def sub(pattern, repl, count=1):
    global s
    s2, n = re.subn(pattern, repl, s, count=count, flags=re.S)
    assert n >= 1, pattern
    s = s2


# the Summary's clause of the latest host: the last "(DATES, seed 1 from A to
# B, seed 2 from C to D)" before the table; its dates and ends are rewritten,
# its start Ns kept
summary_end = s.index('\n| N | seeds |')
last = list(re.finditer(r'\(([^()]*?), seed 1 from (\d+) to \d+,(\s+)seed 2 from (\d+) to \d+\)', s[:summary_end]))
assert last, 'no host clause in the Summary'
c = last[-1]
s = (s[:c.start()] + f'({sessions}, seed 1 from {c.group(2)} to {n1},{c.group(3)}seed 2 from {c.group(4)} to {n2})'
     + s[c.end():])
seed1_cpu = (f"**{V['cpu1']} s = {V['tot1']} days**{'' if FIN[2] else ' (finished)'}" if FIN[1] else
             f"{V['cpu1']} s to N = {n1}, ~{V['tot1']} days extrapolated")
seed2_cpu = (f"**{V['cpu2']} s = {V['tot2']} days**" if FIN[2] else
             f"{V['cpu2']} s to N = {n2}, {V['tot2']} days extrapolated")
in_progress = '' if FIN[2] else f", {'seed 2 ' if FIN[1] else ''}in progress"
sub(r'\| 300 \| 2[^|]*\| seed 1: .*?\|.*?\|.*?\|',
    f"| 300 | 2{in_progress} | seed 1: {seed1_cpu}; seed 2: "
    f"{seed2_cpu} (model: {V['model1']} and {V['model2']} days) | "
    f"{V['st1']} (seed 1, collisions 100-{n1-1}), {V['st2']} (seed 2, 100-{n2-1}) | {V['cap1']} of {n1-100} (seed 1, "
    f"100-{n1-1}), {V['cap2']} of {n2-100} (seed 2) |")
sub(r'N = 300 for a random seed, 10-90% [\d.]+-[\d.]+ days;', f"N = 300 for a random seed, 10-90% {V['p10r']}-{V['p90r']} days;")
sub(r'to [\d.]+-[\d.]+ days of one core \(both laws,', f"to {V['p10r']}-{V['p90r']} days of one core (both laws,")
sub(r'and [\d.]+ days at\n  N = 300 for a random seed', f"and {float(V['rnd_d']):.1f} days at\n  N = 300 for a random seed")
sub(r'\(collisions 100-\d+ of seed 1\n  here: [\d.e-]+ s of simulated time on average, \d+ of \d+ to the cap\)',
    f"(collisions 100-{n1-1} of seed 1\n  here: {V['tsim1']} s of simulated time on average, {V['cap1']} of {n1-100} to the cap)")
if FIN[1]:
    seed1_rest = (f"; its whole growth took {V['tot1']} days of a core (the\n"
                  f"  model below: {V['model1']} days for its radii)")
else:
    seed1_rest = (f", which gives ~{V['left1_d']} days for its remaining {V['left1_n']}\n"
                  f"  collisions, ~{V['tot1']} days for the whole growth if no smaller monomer comes\n"
                  f"  (the model below, which allows for one: {V['model1']} days)")
sub(r'`scripts/growth_pieces.py`\), [\d.]+ s on average over seed 1\'s\n  collisions 100-\d+[,;] .*?\)\. Seed 2\'s collisions\n'
    r'  cost more, [\d.]+ s per sphere over 100-\d+ \([\d.]+ s with collision 137 at\n'
    r'  the fast hosts\' 1.0e7 particle-steps/s\), (?:~[\d.-]+ days for its whole\n  growth|and its whole growth\n'
    r'  took [\d.]+ days) \(model: [\d.]+ days\)',
    f"`scripts/growth_pieces.py`), {V['rate1']} s on average over seed 1's\n  collisions 100-{n1-1}{seed1_rest}. Seed 2's collisions\n"
    f"  cost more, {V['rate2']} s per sphere over 100-{n2-1} ({V['rate2b']} s with collision 137 at\n"
    f"  the fast hosts' 1.0e7 particle-steps/s), "
    + (f"and its whole growth\n  took {V['tot2']} days" if FIN[2] else f"{V['tot2']} days for its whole\n  growth")
    + f" (model: {V['model2']} days)")
for k in (1, 2):
    i = s.index(f"Pieces of `N300_seed{k}.txt`")
    j = s.index("\n", re.compile(r'\n(At|Finished at) N = ').search(s, i).start() + 1)
    s = s[:i] + P[k] + s[j:]
sub(r'- The (extrapolation assumes that no smaller monomer comes; the cost model\n  \("Cost from seed to seed", below\), '
    r'which allows for one, expects [\d.]+\n  days for this growth\.|cost model \("Cost from seed to seed", below\) gives '
    r'[\d.]+ days\n  for this growth\'s radii, [\d.]+ of the time it took\.)',
    f"- The cost model (\"Cost from seed to seed\", below) gives {V['model1']} days\n  for this growth's radii, "
    f"{float(V['ratio1']):.2f} of the time it took." if FIN[1] else
    f"- The extrapolation assumes that no smaller monomer comes; the cost model\n  (\"Cost from seed to seed\", below), "
    f"which allows for one, expects {V['model1']}\n  days for this growth.")
sub(r'its cost per sphere in motion over 100-\d+ is\n  [\d.]+ s with collision 137',
    f"its cost per sphere in motion over 100-{n2-1} is\n  {V['rate2b']} s with collision 137")
sub(r'The cost model (expects [\d.]+ days\n  for this growth|gives [\d.]+ days\n  for this growth\'s radii, [\d.]+ of the '
    r'time it took)\.',
    f"The cost model gives {V['model2']} days\n  for this growth's radii, {float(V['ratio2']):.2f} of the time it took."
    if FIN[2] else f"The cost model expects {V['model2']} days\n  for this growth.")
if FIN[2]:
    measured = f"seed 1: {V['cpu1']} s = {V['tot1']} days; seed 2: {V['cpu2']} s = {V['tot2']} days"
    ranks = f"seed 1: {V['pct1']}%, seed 2: {V['pct2']}%"
    ratios = f"{float(V['ratio1']):.2f}, {float(V['ratio2']):.2f}"
elif FIN[1]:
    measured = f"seed 1: {V['cpu1']} s = {V['tot1']} days; seed 2 in progress (extrapolated per sphere: {V['tot2']} days)"
    ranks = f"seed 1: {V['pct1']}%, seed 2: {V['pct2']}% (to N = {n2})"
    ratios = f"{float(V['ratio1']):.2f}, {float(V['ratio2']):.2f} (seed 2 so far)"
else:
    measured = f"in progress (2 seeds; extrapolated per sphere: ~{V['tot1']} and {V['tot2']} days)"
    ranks = f"seed 1: {V['pct1']}% (to N = {n1}), seed 2: {V['pct2']}% (to N = {n2})"
    ratios = f"{float(V['ratio1']):.2f}, {float(V['ratio2']):.2f} (so far)"
sub(r'\| 300 \| (in progress \(2 seeds|seed 1: \d+ s = ).*?\n',
    f"| 300 | {measured} | {V['rnd_s']} s = {V['rnd_d']} days ({V['p10']}-{V['p90']} days) | {V['cv']} | {ranks} | {ratios} |\n")
# the model against the growths: in progress, or for seed 1 finished (its q(k) then cover seed 2's collisions to N = 300)
than = lambda model, *extrapolated: 'more than' if float(model) > max(map(float, extrapolated)) else (
    'less than' if float(model) < min(map(float, extrapolated)) else 'within')
if FIN[2]:
    sub(r'- (Seed 1, finished, took|Seed 1 took).*?\n  \(Seed 2\'s CPU includes',
        f"- Seed 1 took **{V['tot1']} days** and seed 2 **{V['tot2']} days**; the model gives\n"
        f"  **{V['model1']}** and **{V['model2']} days** for their radii.\n"
        f"  (Seed 2's CPU includes")
elif FIN[1]:
    sub(r'- (For the two growths in progress the model expects|Seed 1, finished, took).*?\n  \(Seed 2\'s CPU includes',
        f"- Seed 1, finished, took **{V['tot1']} days**; the model gives **{V['model1']} days** for\n"
        f"  its radii. For seed 2, in progress, it expects **{V['model2']} days** in all, "
        f"{than(V['model2'], V['tot2lo'], V['tot2hi'])}\n"
        f"  the extrapolation per sphere in motion ({V['tot2']} days); for its\n"
        f"  collisions past N = {n2} it takes q from seed 1's (the moving mean above).\n"
        f"  (Seed 2's CPU includes")
else:
    sub(r'\*\*[\d.]+ days\*\* \(seed 1\)\n  and \*\*[\d.]+ days\*\* \(seed 2\) in all, more than the extrapolations per\n'
        r'  sphere in motion \(~[\d.]+ and ~[\d.-]+ days\)',
        f"**{V['model1']} days** (seed 1)\n  and **{V['model2']} days** (seed 2) in all, more than the extrapolations per\n"
        f"  sphere in motion (~{V['tot1']} and {V['tot2']} days)")
    sub(r', [\d.e-]+ s now\) to N = 300\.', f", {V['q']} s now) to N = 300.")
row = f"| {label} | {n1} | {n2} | {V['model1']} | {V['model2']} | {V['rnd_d']} |\n"
if row not in s:
    i = s.index("| checkpoints (UTC) | seed 1 at N |")
    j = s.index("\n\n", i) + 1
    s = s[:j] + row + s[j:]
sub(r'\(seed 1: 8 of collisions 89-99, \d+ of 100-\d+; seed 2: \d+ of 100-\d+;',
    f"(seed 1: 8 of collisions 89-99, {V['cap1']} of 100-{n1-1}; seed 2: {V['cap2']} of 100-{n2-1};")
sub(r'whose pieces average [\d.]+-[\d.]+e-4 s of simulated time',
    f"whose pieces average {min(V['tsims']) * 1e4:.1f}-{max(V['tsims']) * 1e4:.1f}e-4 s of simulated time")

# numbers derived from the cost model: its pace, the random seed at two
# hosts' paces, the speed-up over the reference code (1.06e7 s for N = 300,
# the figure; the range is widened to multiples of 5 so that it
# holds the exact one), and the seeds' radii percentiles
pace = float(re.search(r'at P = ([\d.e+]+)', cm).group(1))
rnd = float(V['rnd_d'])
rnd_xeon = f"{rnd * pace / XEON:.1f}"
sub(r'the model takes [\d.]+e6\n  particle-steps/s', f"the model takes {pace / 1e6:.1f}e6\n  particle-steps/s")
sub(r"at the Xeon's ~7\.9e6 a random seed takes ~[\d.]+(\s+)days",
    f"at the Xeon's ~7.9e6 a random seed takes ~{rnd_xeon}\\g<1>days")
totals = [float(V['tot1']), float(V['tot2lo']), float(V['tot2hi']), float(V['model1']), float(V['model2'])]
lo, hi = min(totals), max(totals)
ref = 1.06e7 / 86400
fast_lo, fast_hi = int(ref / hi // 5 * 5), int(-(-ref / lo // 5) * 5)
sub(r"~\d+-\d+x faster per growth \(1\.06e7 s\n  against [\d.]+-[\d.]+ days; \d+x at the random seed's [\d.]+\)",
    f"~{fast_lo}-{fast_hi}x faster per growth (1.06e7 s\n  against {lo:.1f}-{hi:.1f} days; {ref / rnd:.0f}x at the random "
    f"seed's {V['rnd_d']})")
m = re.search(r'\(seeds 1-9, each at its largest N: \d+, \d+, ((?:\d+,\s+)*\d+)%, mean \d+%, [\d.]+ standard errors? '
              r'(?:below|above) 50%', s)
assert m, 'radii percentiles'
pct = [int(V['pct1']), int(V['pct2'])] + [int(x) for x in re.findall(r'\d+', m.group(1))]
mean = sum(pct) / len(pct)
z = (mean - 50) / (100 / 12 ** 0.5 / len(pct) ** 0.5)  # a uniform percentile's standard error of the mean
assert abs(z) < 2, f'the radii percentiles lie {z:.1f} standard errors from 50%: the text says "chance"; reread it'
s = (s[:m.start()] + f"(seeds 1-9, each at its largest N: {V['pct1']}, {V['pct2']}, {m.group(1)}%, mean {mean:.0f}%, "
     f"{abs(z):.1f} standard error{'' if f'{abs(z):.1f}' == '1.0' else 's'} {'below' if z < 0 else 'above'} 50%"
     + s[m.end():])

# the ETA backtest table and the ranges the text gives from it
i = s.index('| file | collisions known |')
j = s.index('\n\n', i) + 1
s = s[:i] + eta + s[j:]
E = [l.split('|')[1:6] for l in eta.splitlines()[2:]]
E = [(f.strip(), int(n), float(e), float(c)) for f, _, n, e, c in E]


def rng(xs):
    f = [f"{x:.2f}" if x < 0.2 else f"{x:.1f}" for x in (min(xs), max(xs))]
    return f"{f[0]}-{f[1]}"


seed1_cap = rng([c for f, n, e, c in E if f.startswith('N300_seed1.txt')])
seed2_cap = rng([c for f, n, e, c in E if f.startswith('N300_seed2.txt') and n < 98])
sub(r'is within [\d.]+-[\d.]+ of the time taken for seed 1 from N = 10 on, and for\nseed 2 at [\d.]+-[\d.]+ until its collision 98',
    f"is within {seed1_cap} of the time taken for seed 1 from N = 10 on, and for\nseed 2 at {seed2_cap} until its collision 98")

# the latest host's row of "Hosts": its collisions and pace, from the pieces
# whose note names it
i = s.index('| host, as `/proc/cpuinfo` names it |')
j = s.index('\n\n', i)
rows_h = s[i:j].split('\n')
cells = rows_h[-1].split('|')
host = cells[1].strip().split(' (')[0]
spans, paces = [], []
for k in (1, 2):
    mine = [c for c in ROWS[k] if host in c[1]]
    assert mine, f'no piece of seed {k} names the latest host "{host}"'
    first, last = mine[0][2].split()[0].split('-')[0], mine[-1][2].split()[0].split('-')[-1]
    spans.append(f'{first}-{last}')
    paces += [float(c[10]) / 1e6 for c in mine]
cells[2], cells[3], cells[4] = f" {sessions} ", f" {'; '.join(spans)} ", f" {min(paces):.1f}-{max(paces):.1f} "
rows_h[-1] = '|'.join(cells)
s = s[:i] + '\n'.join(rows_h) + s[j:]
sub(r'## Summary \(\d{4}-\d\d-\d\d\)', f"## Summary ({label.split()[0]})")

# the prose that seed 1's finish changes: the N = 300 section's heading and its account of the runs (to when, from its
# last piece), the ETA backtest's command, seed 1's work against what 30 minutes buy, the "what is reachable" clause
work1 = sum(c['steps'] * (c['index'] + 1) for c in json.load(open(growth(1) + '.json'))['collisions'])


def finished_when(k):
    """(the day, the day and time UTC) at which seed k's growth finished: the end of its last piece."""
    m = re.match(r'(\d{4}-\d\d-\d\d) \d\d:\d\d-(?:(\d{4}-\d\d-\d\d) )?(\d\d:\d\d) UTC',
                 read_pieces(f'{K}/N300_seed{k}.txt.pieces.tsv')[-1][2])
    assert m, f"the last piece of seed {k} does not start with its time"
    return m.group(2) or m.group(1), f"{m.group(2) or m.group(1)} {m.group(3)}"


if FIN[1]:
    day, when = finished_when(1)
sub(r'\*\*The defaults to N = 300, seed 1, (in progress|finished on [\d-]+):',
    f"**The defaults to N = 300, seed 1, {f'finished on {day}' if FIN[1] else 'in progress'}:")
sub(r'(goes|went) on from `N100_seed1.txt` there, and run again it (resumes|resumed) from its own\n'
    r'checkpoint `N300_seed1.txt.partial`, one session at a time (since|from)\n2026-12-17 23:55 UTC '
    r'(to [\d-]+ [\d:]+ UTC, when it reached N = \d+ \(aggregate\n`N300_seed1.txt`, sidecar `N300_seed1.txt.json`; |\()',
    "went on from `N100_seed1.txt` there, and run again it resumed from its own\ncheckpoint `N300_seed1.txt.partial`, "
    f"one session at a time from\n2026-12-17 23:55 UTC to {when} UTC, when it reached N = {n1} (aggregate\n"
    "`N300_seed1.txt`, sidecar `N300_seed1.txt.json`; " if FIN[1] else
    "goes on from `N100_seed1.txt` there, and run again it resumes from its own\ncheckpoint `N300_seed1.txt.partial`, "
    "one session at a time since\n2026-12-17 23:55 UTC (")
sub(r'scripts/eta_backtest.py \$R/partial/kinetic/N300_seed1\.txt(\.partial)? \$R/partial/kinetic/N300_seed2\.txt(\.partial)? ',
    f"scripts/eta_backtest.py $R/{growth(1)[len(R) + 1:]} $R/{growth(2)[len(R) + 1:]} ")
sub(r'~\d+x from seed 1\'s (collisions so far|growth), [\d.]+e12 particle-steps\)',
    f"~{work1 / 1.6e10:.0f}x from seed 1's {'growth' if FIN[1] else 'collisions so far'}, {work1 / 1e12:.1f}e12 particle-steps)")
sub(r"\(both laws, extrapolated;\nthe defaults' growth to N = 300 (is being measured, below|measured below: seed 1 finished, "
    r"seed 2\nin progress|measured below: two seeds, [\d.]+ and [\d.]+\ndays)\)",
    "(both laws, extrapolated;\nthe defaults' growth to N = 300 " +
    (f"measured below: two seeds, {V['tot1']} and {V['tot2']}\ndays)" if FIN[2] else
     "measured below: seed 1 finished, seed 2\nin progress)" if FIN[1] else "is being measured, below)"))
# the prose that seed 2's finish changes: the N = 300 section's heading, seed 2's account of its runs, the commands
# that read its file
sub(r'## The defaults at N = 300( \(in progress\))?\n', f"## The defaults at N = 300{'' if FIN[2] else ' (in progress)'}\n")
if FIN[2]:
    day2, when2 = finished_when(2)
sub(r'\*\*Seed 2, (in progress \(since|finished on [\d-]+ \(started) 2026-12-18 evening\):\*\*',
    f"**Seed 2, {f'finished on {day2} (started' if FIN[2] else 'in progress (since'} 2026-12-18 evening):**")
sub(r'(checkpoint `N300_seed2\.txt\.partial`|aggregate `N300_seed2\.txt`, sidecar `N300_seed2\.txt\.json`), log '
    r'`N300_seed2\.log`, pieces\n`N300_seed2\.txt\.pieces\.tsv`(; it reached N = \d+ on [\d-]+ [\d:]+ UTC)?\. '
    r'From 2026-12-24 03:28 UTC it (runs|ran) on',
    ("aggregate `N300_seed2.txt`, sidecar `N300_seed2.txt.json`, log `N300_seed2.log`, pieces\n"
     f"`N300_seed2.txt.pieces.tsv`; it reached N = {n2} on {when2} UTC. From 2026-12-24 03:28 UTC it ran on") if FIN[2] else
    ("checkpoint `N300_seed2.txt.partial`, log `N300_seed2.log`, pieces\n"
     "`N300_seed2.txt.pieces.tsv`. From 2026-12-24 03:28 UTC it runs on"))
s, n = re.subn(r'(scripts/(growth_pieces|timestep_summary)\.py results/growth_benchmark_runs/)partial/kinetic/N300_seed2\.txt'
               r'(\.partial)?\n', lambda m: f"{m.group(1)}{growth(2)[len(R) + 1:]}\n", s)
assert n == 2, "the growth_pieces.py and timestep_summary.py commands on seed 2"
md_path, md = p, s
p = 'README.md'
r = open(p).read()


def sub_readme(pattern, repl):
    """Rewrite the one match of pattern in README.md's text."""
    global r
    r, n = re.subn(pattern, repl, r)
    assert n == 1, pattern


sub_readme(r'\((extrapolated from growths to N = \d+ and N = \d+ so far|one growth took [\d.]+ days; the other,\s+'
           r'extrapolated from N = \d+ so far, ~[\d.-]+ days|two growths took [\d.]+ and [\d.]+ days)\)',
           f"(two growths took {V['tot1']} and {V['tot2']} days)" if FIN[2] else
           f"(one growth took {V['tot1']} days; the other,\n  extrapolated from N = {n2} so far, {V['tot2']} days)" if FIN[1] else
           f"(extrapolated from growths to N = {n1} and N = {n2} so far)")
sub_readme(r'\([\d.]+ days on average for a random seed, 10-90% [\d.]+-[\d.]+ days;',
           f"({float(V['rnd_d']):.1f} days on average for a random seed, 10-90% {V['p10r']}-{V['p90r']} days;")
sub_readme(r'[\d.]+e6 particle-steps/s over the', f"{pace / 1e6:.1f}e6 particle-steps/s over the")
sub_readme(r'\(~[\d.]+ days for a(\s+)random seed at its pace\)', f"(~{rnd_xeon} days for a\\g<1>random seed at its pace)")
# the 2.6 GHz Zen 4's paces, 7.8e6 and 5.1e6 ("Hosts")
sub_readme(r"of the Xeon's pace(\s+)\(~[\d.]+-[\d.]+ days\)",
           f"of the Xeon's pace\\g<1>(~{rnd * pace / 7.8e6:.1f}-{rnd * pace / 5.1e6:.1f} days)")
n300_eta = rng([e for f, n, e, c in E if f.startswith('N300')])
n300_cap = rng([c for f, n, e, c in E if f.startswith('N300')])
n100_eta, n100_cap = rng([e for f, n, e, c in E if f.startswith('N100')]), rng([c for f, n, e, c in E if f.startswith('N100')])
sub_readme(r'`eta` gave [\d.]+-[\d.]+\nof the time taken and `at the cap` [\d.]+-[\d.]+; for a growth to N = 100,\n'
           r'[\d.]+-[\d.]+ and [\d.]+-[\d.]+ ',
           f"`eta` gave {n300_eta}\nof the time taken and `at the cap` {n300_cap}; for a growth to N = 100,\n{n100_eta} and "
           f"{n100_cap} ")
open(f'{R}/cost_model/N300.txt', 'w').write(cm)
open(md_path, 'w').write(md)
open(p, 'w').write(r)

per_sphere = [float(c[11]) for k in (1, 2) for c in ROWS[k]]
print(f"by hand: the latest host's pace is {min(paces):.1f}-{max(paces):.1f}e6 particle-steps/s (check the pace "
      f"paragraph and results/engine_benchmark.md, and that both give the dates {sessions}); the pieces cost {min(per_sphere):.2f}-{max(per_sphere):.2f} s per "
      f"sphere in motion (check the Summary's range, which leaves out the slow hosts)")
