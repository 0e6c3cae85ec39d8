#!/usr/bin/python3
"""make study: the simulated user study online (launch/user_study.launch) for both settings as the paper ran it --
grocery on Baxter with zero-G pushes, household on the PR2 with interactive corrections -- once per seed, each run
with a fresh learner store and a private loopback roscore. Results: results/study/<setting>/seed_<s>/study.csv and
summary.md, and results/study/README.md: per profile the mean over the seeds (and the spread), then every run.
Usage: run_study.py REPO_ROOT [SETTING ...] [--seeds 1,2,3] [--out DIR] [--arg NAME:=VALUE ...] [--report-only]
(--report-only rewrites README.md from the runs already in DIR)"""
import argparse
import csv
import glob
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import coactive_record  # noqa: E402

SETTINGS = {
    'grocery': dict(urdf='baxter.urdf', config='baxter_config.yaml', base_link='base', tip_link='right_gripper',
                    learner_suffix='@baxter', correction='zero_g', num_candidates='80',
                    title='Simulated user study online: grocery checkout on Baxter (zero-G)'),
    'household': dict(urdf='pr2.urdf', config='pr2_config.yaml', base_link='base_link',
                      tip_link='r_gripper_tool_frame', learner_suffix='@pr2', correction='interactive',
                      num_candidates='60', title='Simulated user study online: household on the PR2 (interactive)'),
}


def task_files(root, setting):
    files = sorted(glob.glob(os.path.join(root, 'tasks', setting, '*.yaml')))
    return [f for f in files if not os.path.basename(f).startswith('fixture_')]


def run_setting(root, setting, out, seed, extra):
    s = SETTINGS[setting]
    os.makedirs(out)
    store = tempfile.mkdtemp(prefix='coactive_study_store_')
    env = dict(os.environ)
    port = coactive_record.loopback_ros_env(env)
    command = ['roslaunch', '-p', str(port), os.path.join(root, 'launch', 'user_study.launch'),
               'urdf:=' + os.path.join(root, 'urdf', s['urdf']), 'config:=' + os.path.join(root, 'urdf', s['config']),
               'base_link:=' + s['base_link'], 'tip_link:=' + s['tip_link'], 'learner_suffix:=' + s['learner_suffix'],
               'correction:=' + s['correction'], 'num_candidates:=' + s['num_candidates'], 'title:=' + s['title'],
               'task_files:=' + ' '.join(task_files(root, setting)), 'results_dir:=' + out, 'store_dir:=' + store,
               'seed:=%d' % seed] + extra
    log_path = os.path.join(tempfile.gettempdir(), 'coactive_study_%s_%d_%d.log' % (setting, seed, os.getpid()))
    print('study %s, seed %d: roslaunch launch/user_study.launch ... (log: %s)' % (setting, seed, log_path),
          flush=True)
    with open(log_path, 'w') as log:
        launch = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=log, text=True)
        try:
            for line in launch.stdout:
                log.write(line)
                if line.startswith('study '):
                    print(line, end='', flush=True)
            launch.wait()
        finally:
            coactive_record.stop(launch, grace=20.0)
            shutil.rmtree(store, ignore_errors=True)
    summary = os.path.join(out, 'summary.md')
    if not os.path.exists(summary):
        print('study %s FAILED: no %s (see %s)' % (setting, summary, log_path))
        return None
    with open(summary) as f:
        return f.read()


def mean_table(setting, runs):
    """Per profile, the mean over the runs of: re-rank and correction feedbacks per task, satisfied and satisfiable
    shares (min-max of the satisfied share over the runs); and over all runs, the corrections after which the top's
    label was lower than before."""
    by_profile = {}
    for rows in runs:
        per = {}
        for r in rows:
            per.setdefault(r['profile'], []).append(r)
        for profile, rs in per.items():
            n = float(len(rs))
            by_profile.setdefault(profile, []).append((
                sum(int(r['rerank']) for r in rs) / n, sum(int(r['corrections']) for r in rs) / n,
                sum(int(r['satisfied']) for r in rs) / n, sum(int(r['satisfiable']) for r in rs) / n,
                sum(int(r['corrections_lowered']) for r in rs), sum(int(r['corrections']) for r in rs)))
    lines = ['| %s user | re-rank / task | corrections / task | satisfied (min-max over runs) | satisfiable | '
             'corrections that lowered the top (all runs) |' % setting,
             '| --- | --- | --- | --- | --- | --- |']
    for profile, values in by_profile.items():
        k = float(len(values))
        sat = [v[2] for v in values]
        lines.append('| %s | %.1f | %.1f | %.2f (%.2f-%.2f) | %.2f | %d of %d |' % (
            profile, sum(v[0] for v in values) / k, sum(v[1] for v in values) / k, sum(sat) / k, min(sat), max(sat),
            sum(v[3] for v in values) / k, sum(v[4] for v in values), sum(v[5] for v in values)))
    return '\n'.join(lines) + '\n'


def main():
    parser = argparse.ArgumentParser(description='make study: the simulated user study through the nodes')
    parser.add_argument('root')
    parser.add_argument('settings', nargs='*', default=['grocery', 'household'])
    parser.add_argument('--seeds', default='1,2,3')
    parser.add_argument('--out', default=None, help='results directory (default: ROOT/results/study)')
    parser.add_argument('--arg', action='append', default=[], help='extra user_study.launch argument NAME:=VALUE')
    parser.add_argument('--report-only', action='store_true', help='rewrite README.md from the runs in --out')
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    top = args.out or os.path.join(root, 'results', 'study')
    seeds = [int(s) for s in args.seeds.split(',')]
    start = time.time()
    means, parts = [], []
    # README.md covers every setting in the directory: the ones run now, and the others' earlier runs as they are.
    unknown = [s for s in args.settings if s not in SETTINGS]
    if unknown:
        print('study: unknown setting(s) %s (known: %s)' % (', '.join(unknown), ', '.join(SETTINGS)))
        return 2
    earlier = [s for s in SETTINGS if s not in args.settings and
               all(os.path.exists(os.path.join(top, s, 'seed_%d' % seed, 'summary.md')) for seed in seeds)]
    for setting in [s for s in SETTINGS if s in args.settings or s in earlier]:
        report_only = args.report_only or setting in earlier
        if not report_only:
            shutil.rmtree(os.path.join(top, setting), ignore_errors=True)
        runs = []
        for seed in seeds:
            out = os.path.join(top, setting, 'seed_%d' % seed)
            if report_only:
                with open(os.path.join(out, 'summary.md')) as f:
                    text = f.read()
            else:
                text = run_setting(root, setting, out, seed, args.arg)
            if text is None:
                return 1
            with open(os.path.join(out, 'study.csv')) as f:
                runs.append(list(csv.DictReader(f)))
            parts.append(('#' + text) if text.startswith('# ') else text)
        means.append(mean_table(setting, runs))
    with open(os.path.join(top, 'README.md'), 'w') as f:
        f.write('# Simulated user study through the nodes (`make study`)\n\n'
                'Written by src/coactive_demo/scripts/run_study.py (launch/user_study.launch, '
                'coactive_demo/user_study.h), seeds %s%s; per task: `<setting>/seed_<s>/study.csv`. '
                'The offline study without proposals is in results/eval/report.md. The runs are not repeatable to '
                'the digit: the proposer and the planner work to wall-clock budgets. How far each user can be satisfied at all '
                '(the s* diagnosis per profile) and the runs with other settings: results/eval/analysis.md, '
                '"the simulated user study online".\n\n'
                '## Mean over the runs\n\n%s\n## Every run\n\n%s' % (
                    args.seeds, (' (' + ' '.join(args.arg) + ')') if args.arg else '', '\n'.join(means), '\n'.join(parts)))
    print('study: done in %.0f s; results in %s' % (time.time() - start, top))
    return 0


if __name__ == '__main__':
    sys.exit(main())
