# %% [markdown]
# # mintime from Python: solve, verify a law, plot
#
# A notebook in script form (cells marked `# %%`, as Jupyter, VS Code and jupytext read them);
# CTest runs it without a display and checks what it prints. Run it yourself with
# `PYTHONPATH=build/python python3 docs/examples/08_python_notebook.py [OUTPUT_DIR]`.

# %%
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed; the figures go to files
import matplotlib.pyplot as plt
import numpy as np

import mintime

output = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(output, exist_ok=True)

# %% [markdown]
# ## 1. Solve: the double integrator from (π, 0) to rest, |u| ≤ 1
# The closed form is T = 2√π = 3.5449077 s with one switch at √π; trapezoidal collocation
# overestimates T by about T/N², and `refine=True` moves the switch to rounding.

# %%
result = mintime.solve("double-integrator", x1=math.pi, intervals=100, refine=True)
print(f"collocation tf = {result.final_time:.6f} s, refined tf = {result.refinement.final_time:.12f} s "
      f"(closed form {2 * math.sqrt(math.pi):.12f})")

fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6, 5))
top.plot(result.times, result.states[:, 0], label="x1")
top.plot(result.times, result.states[:, 1], label="x2")
top.legend()
bottom.step(result.times, result.controls[:, 0], where="post", label="u")
bottom.plot(result.costate_times, result.costates[:, 1], label="λ2")
bottom.set_xlabel("t, s")
bottom.legend()
fig.tight_layout()
fig.savefig(os.path.join(output, "double_integrator.png"), dpi=100)

# %% [markdown]
# ## 2. Verify a law written in Python
# The paper's switching-curve law, v = −sgn(e + ė|ė|/2), on the paper's case: every condition
# (closed loop, collocation, Pontryagin, HJB, the nonlinear arm) passes. A wrong law fails.

# %%
def paper_law(t, x):
    s = x[0] + x[1] * abs(x[1]) / 2.0
    return -1.0 if s > 0 else (1.0 if s < 0 else 0.0)


light = dict(closed_loop_step=1e-4, coverage_samples=8, meshes="50,100,200",
             no_torque_budget=True)
report = mintime.verify(paper_law, **light)
print(f"paper law: verdict: {report.verdict} ({len(report.checks)} checks)")
wrong = mintime.verify(lambda t, x: -paper_law(t, x), **light)
print(f"sign error: verdict: {wrong.verdict}, failed: {', '.join(wrong.failed)}")

# %% [markdown]
# ## 3. Reproduce the paper's run on the nonlinear arm
# Noise-free, the joints arrive at the paper's 3.23 s and 3.55 s; with the paper's ±0.03 rad noise
# and the Kalman observer the controller sees estimates (the dotted line), and arrives later
# (docs/results.md).

# %%
run = mintime.reproduce()
for joint in run.joints:
    print(f"joint arrival {joint['arrival_time']:.2f} s (closed form {joint['closed_form_arrival_time']:.5f} s)")
noisy = mintime.reproduce(noise=True, seed=1)

fig, ax = plt.subplots(figsize=(6, 3))
ax.plot(run.t, run.theta[:, 0], label="θ1")
ax.plot(run.t, run.theta[:, 1], label="θ2")
ax.plot(noisy.t, noisy.estimated_theta[:, 0], ":", label="θ1 estimated under noise")
ax.set_xlabel("t, s")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(output, "arm.png"), dpi=100)
print("figures written:", ", ".join(sorted(f for f in os.listdir(output) if f.endswith(".png"))))
