#!/usr/bin/python3
"""Learning curve of a demo run: nDCG@1, nDCG@3 and the top trajectory's label after every feedback, from
progress.csv (written by demo_user_node). Usage: plot_demo.py RESULTS_DIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402


def main(results):
    with open(os.path.join(results, 'progress.csv')) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit('progress.csv is empty')
    steps = range(len(rows))
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    top.plot(steps, [float(r['ndcg_at_1']) for r in rows], 'o-', label='nDCG@1')
    top.plot(steps, [float(r['ndcg_at_3']) for r in rows], 's--', label='nDCG@3')
    top.set_ylim(0, 1.05)
    top.set_ylabel('nDCG (true s* labels)')
    top.legend(loc='upper left', bbox_to_anchor=(1.0, 1.0), fontsize=8)
    bottom.plot(steps, [int(r['top_label']) for r in rows], 'o-', color='tab:red')
    bottom.set_ylim(0.5, 5.5)
    bottom.set_ylabel('top trajectory label')
    bottom.set_xlabel('decision (one per feedback, plus the last of each task)')
    previous = None
    for i, r in enumerate(rows):
        if r['task'] != previous:
            for axis in (top, bottom):
                axis.axvline(i - 0.5, color='grey', linewidth=0.8)
            top.text(i - 0.35, 0.03, r['task_id'].split('/')[-1], fontsize=7, rotation=90, va='bottom')
            previous = r['task']
    top.set_title('coactive demo: the simulated person trains the robot, task by task')
    fig.tight_layout()
    out = os.path.join(results, 'learning_curve.png')
    fig.savefig(out, dpi=110)
    print('wrote ' + out)


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else '.')
