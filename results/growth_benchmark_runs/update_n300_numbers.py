#!/usr/bin/python3
"""Carry the N = 300 benchmark growths' numbers into the docs after a session.

Regenerates, in results/growth_benchmark.md, the pieces tables
(scripts/growth_pieces.py), and rewrites the numbers of the Summary, the
N = 300 section, the cost-model section (adds a row to its history table)
and "Collisions that run to the full 5e-4 s" from them and from
results/growth_benchmark_runs/cost_model/N300.txt; in README.md the
"extrapolated from growths to N = .." line and the cluster budget. The old
numbers are found by pattern, so it runs on the text as the last session
left it; a pattern that no longer matches stops it (assert) before
anything is written. Run from the repository root, after the growths
stopped, their pieces lines were written and the cost model was rerun:

    results/growth_benchmark_runs/update_n300_numbers.py '2026-12-22 02:35' '2026-12-22'

(the label of the cost model's history row, and the dates of the sessions
on the latest host for the Summary, whose last "(DATES, seed 1 from A to B,
seed 2 from C to D)" clause gets these dates and the new ends; a new host
needs a clause of its own there first, by hand, with its start Ns as both
ends); then check `git diff` and the ETA backtest table
(scripts/eta_backtest.py, its command in growth_benchmark.md).
"""
import json
import re
import subprocess
import sys

label, sessions = sys.argv[1], sys.argv[2]
R = 'results/growth_benchmark_runs'
K = f'{R}/partial/kinetic'


def pieces(k):
    return subprocess.run(['/usr/bin/python3', 'scripts/growth_pieces.py', f'{K}/N300_seed{k}.txt.partial'],
                          capture_output=True, text=True, check=True).stdout.strip()


P = {k: pieces(k) for k in (1, 2)}
V = {}
for k in (1, 2):
    t = P[k]
    row = [l for l in t.splitlines() if l.startswith('| **all pieces**')][0].split('|')
    V[f'st{k}'] = row[6].strip().split()[0]
    V[f'cap{k}'] = int(row[7])
    V[f'tsim{k}'] = row[8].strip()
    V[f'rate{k}'] = row[11].strip()
    m = re.search(r'At N = (\d+): (\d+) s of CPU.*?the (\d+) collisions to N = 300 need \d+ s \(([\d.]+) days\): ([\d.]+) days', t)
    V[f'n{k}'], V[f'cpu{k}'], V[f'left{k}_n'], V[f'left{k}_d'], V[f'tot{k}'] = m.groups()
    tsims = [float(l.split('|')[8]) for l in t.splitlines() if l.startswith('| 20')]
    V.setdefault('tsims', []).extend(tsims)
n1, n2 = int(V['n1']), int(V['n2'])
# seed 2 with collision 137 (1722 s on the AVX2 host at 2.27e6/s) at 1.0e7/s
d2 = json.load(open(f'{K}/N300_seed2.txt.partial.json'))
spheres = sum(c['index'] + 1 for c in d2['collisions'] if c['index'] >= 100)
cpu_over = float([l for l in P[2].splitlines() if l.startswith('| **all pieces**')][0].split('|')[3])
V['rate2b'] = f"{(cpu_over - 1722 * (1 - 0.227)) / spheres:.2f}"
left2 = sum(k + 1 for k in range(n2, 300))
V['tot2lo'] = f"{(int(V['cpu2']) - 1722 * (1 - 0.227) + float(V['rate2b']) * left2) / 86400:.2f}"
V['tot2'] = f"~{V['tot2lo']}-{V['tot2']}"
cm = open(f'{R}/cost_model/N300.txt').read()
qv = float(re.search(r'past that ([\d.e+-]+) s', cm).group(1))
V['q'] = f"{qv:.2e}".replace('e-04', 'e-4')
rows = {}
for l in cm.splitlines():
    m = re.match(r'\S*N300_seed(\d)\.txt\.partial\s+\d+\s+\d+\s+\S+\s+([\d.]+)\s+(\d+)%\s+\d+\s+\(([\d.]+)\)', l)
    if m:
        rows[int(m.group(1))] = m.groups()[1:]
V['ratio1'], V['pct1'], V['model1'] = rows[1]
V['ratio2'], V['pct2'], V['model2'] = rows[2]
m = re.search(r'mean (\d+) s \(([\d.]+) days\), 10/50/90%: (\d+) / \d+ / (\d+) s', cm)
V['rnd_s'], V['rnd_d'] = m.group(1), m.group(2)
V['p10'], V['p90'] = f"{int(m.group(3)) / 86400:.2f}", f"{int(m.group(4)) / 86400:.2f}"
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
sub(r'\| 300 \| 2, in progress \| seed 1: .*?\|.*?\|.*?\|',
    f"| 300 | 2, in progress | seed 1: {V['cpu1']} s to N = {n1}, ~{V['tot1']} days extrapolated; seed 2: "
    f"{V['cpu2']} s to N = {n2}, {V['tot2']} days extrapolated (model: {V['model1']} and {V['model2']} days) | "
    f"{V['st1']} (seed 1, collisions 100-{n1-1}), {V['st2']} (seed 2, 100-{n2-1}) | {V['cap1']} of {n1-100} (seed 1, "
    f"100-{n1-1}), {V['cap2']} of {n2-100} (seed 2) |")
sub(r'N = 300 for a random seed, 10-90% [\d.]+-[\d.]+ days;', f"N = 300 for a random seed, 10-90% {V['p10r']}-{V['p90r']} days;")
sub(r'and [\d.]+ days at\n  N = 300 for a random seed', f"and {float(V['rnd_d']):.1f} days at\n  N = 300 for a random seed")
sub(r'\(collisions 100-\d+ of seed 1\n  here: [\d.e-]+ s of simulated time on average, \d+ of \d+ to the cap\)',
    f"(collisions 100-{n1-1} of seed 1\n  here: {V['tsim1']} s of simulated time on average, {V['cap1']} of {n1-100} to the cap)")
sub(r'`scripts/growth_pieces.py`\), [\d.]+ s on average over seed 1\'s\n  collisions 100-\d+, which gives ~[\d.]+ days for its remaining \d+\n'
    r'  collisions, ~[\d.]+ days for the whole growth if no smaller monomer comes\n'
    r'  \(the model below, which allows for one: [\d.]+ days\)\. Seed 2\'s collisions\n'
    r'  cost more, [\d.]+ s per sphere over 100-\d+ \([\d.]+ s with collision 137 at\n'
    r'  the fast hosts\' 1.0e7 particle-steps/s\), ~[\d.-]+ days for its whole\n  growth \(model: [\d.]+ days\)',
    f"`scripts/growth_pieces.py`), {V['rate1']} s on average over seed 1's\n  collisions 100-{n1-1}, which gives ~{V['left1_d']} days for its remaining {V['left1_n']}\n"
    f"  collisions, ~{V['tot1']} days for the whole growth if no smaller monomer comes\n"
    f"  (the model below, which allows for one: {V['model1']} days). Seed 2's collisions\n"
    f"  cost more, {V['rate2']} s per sphere over 100-{n2-1} ({V['rate2b']} s with collision 137 at\n"
    f"  the fast hosts' 1.0e7 particle-steps/s), {V['tot2']} days for its whole\n  growth (model: {V['model2']} days)")
for k in (1, 2):
    i = s.index(f"Pieces of `N300_seed{k}.txt`")
    j = s.index("\n", s.index("\nAt N = ", i) + 1)
    s = s[:i] + P[k] + s[j:]
sub(r'expects [\d.]+\n  days for this growth\.', f"expects {V['model1']}\n  days for this growth.")
sub(r'its cost per sphere in motion over 100-\d+ is\n  [\d.]+ s with collision 137',
    f"its cost per sphere in motion over 100-{n2-1} is\n  {V['rate2b']} s with collision 137")
sub(r'The cost model expects [\d.]+ days\n  for this growth\.', f"The cost model expects {V['model2']} days\n  for this growth.")
sub(r'\| 300 \| in progress \(2 seeds; extrapolated per sphere: .*?\n',
    f"| 300 | in progress (2 seeds; extrapolated per sphere: ~{V['tot1']} and {V['tot2']} days) | {V['rnd_s']} s = "
    f"{V['rnd_d']} days ({V['p10']}-{V['p90']} days) | 0.12 | seed 1: {V['pct1']}% (to N = {n1}), seed 2: {V['pct2']}% "
    f"(to N = {n2}) | {float(V['ratio1']):.2f}, {float(V['ratio2']):.2f} (so far) |\n")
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
md_path, md = p, s
p = 'README.md'
r = open(p).read()
r, n = re.subn(r'\(extrapolated from growths to N = \d+ and N = \d+ so far\)',
               f"(extrapolated from growths to N = {n1} and N = {n2} so far)", r)
assert n == 1
r, n = re.subn(r'\([\d.]+ days on average for a random seed, 10-90% [\d.]+-[\d.]+ days;',
               f"({float(V['rnd_d']):.1f} days on average for a random seed, 10-90% {V['p10r']}-{V['p90r']} days;", r)
assert n == 1
open(md_path, 'w').write(md)
open(p, 'w').write(r)
