#!/usr/bin/env python3
"""Plots of `make eval` from the CSV files coactive_eval wrote (fig7.csv, fig8.csv, regret.csv, user_study.csv).

Usage: plot_eval.py <results/eval directory>. Writes fig7_<setting>.png, fig8.png, regret.png, user_study.png
beside the CSV files. Needs python3-matplotlib (Debian's /usr/bin/python3).
"""
import csv
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SPLITS = [("same_env_new_object", "Same environment, different object"),
          ("new_env_same_object", "New environment, same object"),
          ("new_env_new_object", "New environment, different object")]
SERIES = [("manual", "Manual", "tab:gray", "-"), ("oracle_svm", "Oracle-SVM", "tab:purple", "-"),
          ("mmp_online_pretrained", "Pre-trained MMP-online", "tab:orange", "-"),
          ("mmp_online", "Untrained MMP-online", "tab:orange", "--"),
          ("tpp_pretrained", "Pre-trained TPP", "tab:blue", "-"), ("tpp", "Untrained TPP", "tab:blue", "--")]
FEEDBACK = [("approximate_argmax", "Approx-argmax"), ("click_one_from_5", "Click-one-from-5"),
            ("click_one_to_replace_top", "Click-one-to-replace-top"), ("zero_g", "Zero-G / interactive"),
            ("click_one_to_replace_top/jnd", "Click-one-to-replace-top, jnd users (dashed)")]


def read(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def curves(rows, key_fields, value):
    out = defaultdict(list)
    for r in rows:
        out[tuple(r[k] for k in key_fields)].append((int(r["round"]), float(r[value])))
    return {k: sorted(v) for k, v in out.items()}


def plot_fig7(out_dir):
    rows = read(os.path.join(out_dir, "fig7.csv"))
    settings = sorted({r["setting"] for r in rows})
    data = curves(rows, ("setting", "group", "series"), "ndcg3")
    for setting in settings:
        fig, axes = plt.subplots(1, 3, figsize=(13, 3.8), sharey=True)
        for ax, (split, title) in zip(axes, SPLITS):
            for series, label, colour, style in SERIES:
                pts = data.get((setting, split, series))
                if not pts:
                    continue
                ax.plot([p[0] for p in pts], [p[1] for p in pts], style, color=colour, label=label)
            ax.set_title(title, fontsize=10)
            ax.set_xlabel("# feedback")
            ax.set_ylim(0.0, 1.02)
            ax.grid(alpha=0.3)
        axes[0].set_ylabel("nDCG@3")
        axes[-1].legend(fontsize=8, loc="lower right")
        fig.suptitle("Generalisation, %s" % setting)
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, "fig7_%s.png" % setting), dpi=110)
        plt.close(fig)


def plot_fig8(out_dir):
    rows = read(os.path.join(out_dir, "fig8.csv"))
    settings = sorted({r["setting"] for r in rows})
    if not settings:
        return
    data = curves(rows, ("setting", "series"), "ndcg1")
    fig, axes = plt.subplots(1, len(settings), figsize=(6 * len(settings), 3.8), squeeze=False)
    for ax, setting in zip(axes[0], settings):
        for feedback, label in FEEDBACK:
            pts = data.get((setting, feedback))
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], label=label,
                        linestyle="--" if feedback.endswith("/jnd") else "-")
        ax.set_title("Feedback types (TPP untrained), %s" % setting, fontsize=10)
        ax.set_xlabel("# feedback")
        ax.set_ylabel("nDCG@1")
        ax.set_ylim(0.0, 1.02)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "fig8.png"), dpi=110)
    plt.close(fig)


def plot_regret(out_dir):
    rows = read(os.path.join(out_dir, "regret.csv"))
    settings = sorted({r["setting"] for r in rows})
    if not settings:
        return
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for setting in settings:
        pts = [(int(r["T"]), float(r["average_regret"]), float(r["fit_c_over_sqrt_t"]))
               for r in rows if r["setting"] == setting]
        line, = ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", ms=3, label="REG_T, %s" % setting)
        ax.plot([p[0] for p in pts], [p[2] for p in pts], "--", color=line.get_color(),
                label="c/sqrt(T) fit, %s" % setting)
    ax.set_xlabel("T (feedback rounds)")
    ax.set_ylabel("average regret (expert s*)")
    ax.set_title("TPP untrained: average regret vs the O(1/sqrt(T)) shape", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "regret.png"), dpi=110)
    plt.close(fig)


def plot_study(out_dir):
    # The paper protocol's users (report.md has the jnd users' table too).
    rows = [r for r in read(os.path.join(out_dir, "user_study.csv")) if r.get("protocol", "paper") == "paper"]
    settings = sorted({r["setting"] for r in rows})
    if not settings:
        return
    fig, axes = plt.subplots(2, len(settings), figsize=(6 * len(settings), 7), squeeze=False)
    for col, setting in enumerate(settings):
        mine = [r for r in rows if r["setting"] == setting]
        levels = sorted({int(r["difficulty_level"]) for r in mine})
        rr = [sum(int(r["rerank"]) for r in mine if int(r["difficulty_level"]) == lv) /
              max(1, sum(1 for r in mine if int(r["difficulty_level"]) == lv)) for lv in levels]
        zg = [sum(int(r["correction"]) for r in mine if int(r["difficulty_level"]) == lv) /
              max(1, sum(1 for r in mine if int(r["difficulty_level"]) == lv)) for lv in levels]
        ax = axes[0][col]
        w = 0.38
        ax.bar([lv - w / 2 for lv in levels], zg, w, label="Zero-G / interactive")
        ax.bar([lv + w / 2 for lv in levels], rr, w, label="Re-ranking")
        ax.set_xlabel("task difficulty (quintile, 1 easiest)")
        ax.set_ylabel("# feedbacks per task")
        ax.set_title("Feedbacks until satisfied, %s" % setting, fontsize=10)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, axis="y")
        profiles = []
        for r in mine:
            if r["profile"] not in profiles:
                profiles.append(r["profile"])
        self_s = [[float(r["self"]) for r in mine if r["profile"] == p] for p in profiles]
        cross_s = [[float(r["cross"]) for r in mine if r["profile"] == p] for p in profiles]

        def mean(v):
            return sum(v) / len(v) if v else 0.0

        def sd(v):
            m = mean(v)
            return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0

        ax = axes[1][col]
        xs = list(range(len(profiles)))
        ax.bar([x - w / 2 for x in xs], [mean(v) for v in self_s], w, yerr=[sd(v) for v in self_s], label="self")
        ax.bar([x + w / 2 for x in xs], [mean(v) for v in cross_s], w, yerr=[sd(v) for v in cross_s], label="cross")
        ax.set_xticks(xs)
        ax.set_xticklabels(profiles, fontsize=8)
        ax.set_ylim(0, 5.5)
        ax.set_ylabel("Likert score of the learned top")
        ax.set_title("Self and cross scores, %s" % setting, fontsize=10)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "user_study.png"), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_eval.py <results/eval directory>")
    out_dir = sys.argv[1]
    plot_fig7(out_dir)
    plot_fig8(out_dir)
    plot_regret(out_dir)
    plot_study(out_dir)


if __name__ == "__main__":
    main()
