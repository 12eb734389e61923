"""naowalk's Python tools: read LCM logs of a walk (logreader), plot and export them (plots,
csv_export), run walks in parallel (runner), and the command-line programs behind tools/plot,
tools/sweep and tools/reproduce."""
