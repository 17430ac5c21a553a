"""The go2_rescue batch evaluator (rosrun go2_rescue evaluate).

Modules: trials (trial list, paired seed derivation), results (result-file validation),
execution (one trial as a child process: wall-clock limit, retry, cleanup), stats (Wilson,
bootstrap, exact McNemar, Wilcoxon), analysis (per-trial CSV, summary, Markdown/LaTeX
tables), figures, report (docs/results.md), slurm (job-array backend), cli (main).
"""
