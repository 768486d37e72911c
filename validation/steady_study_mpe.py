#!/usr/bin/python3
"""Issue 14, a candidate stop rule evaluated offline on validation/steady_study.py's recordings:
minimal polynomial extrapolation (MPE-k, Cabay & Jackson 1976) of the window-end forces and flux,
stopping once `agree` consecutive extrapolations change by less than tol / safety (worst grain
over the mean grain force, and the total), and the true error there against the tau = 1
reference solved to 1e-10. Not a stop rule of the solver yet: at tau = 1 on the paper scene it
stops within the tolerance, but below tau = 1 the extrapolations agree while still off.

    /usr/bin/python3 validation/steady_study_mpe.py   (after steady_study.py; reads validation/out/steady_study)
"""
import sys
from pathlib import Path

import numpy as np
sys.path.insert(0, str(Path(__file__).resolve().parent))
import steady_study as ss  # noqa: E402
base = Path(__file__).resolve().parent / 'out' / 'steady_study'
def rule(case, trial, k=3, tol=1e-4, safety=2.0, agree=2):
    q_ref, f_ref = ss.read_ref(base / case / 'ref_tau1' / 'ref.csv')
    rec = ss.read_record(base / case / trial / 'record.bin')
    ext = rec[rec['kind'] == 1]  # window ends (monitor's Aitken), their steps are the windows
    raw = rec[rec['kind'] == 0]
    at = {int(s): i for i, s in enumerate(raw['step'])}
    idx = [at[int(s)] for s in ext['step'] if int(s) in at]
    w = raw[idx]
    x = np.concatenate([w['f'].reshape(len(w), -1), w['q'][:, None]], axis=1)
    fmean = np.linalg.norm(w['f'][-1], axis=1).mean()
    ftot = np.linalg.norm(w['f'][-1].sum(axis=0))
    prev = None; ok = 0
    for n in range(k + 1, len(w)):
        e = mpe_safe(x[n - k - 1:n + 1], k)
        f = e[:-1].reshape(-1, 3)
        if prev is not None:
            pf = prev[:-1].reshape(-1, 3)
            d = max(np.linalg.norm(f - pf, axis=1).max() / fmean, np.linalg.norm(f.sum(0) - pf.sum(0)) / ftot)
            ok = ok + 1 if safety * d < tol else 0
            if ok >= agree:
                err = max(np.linalg.norm(f - f_ref, axis=1).max() / np.linalg.norm(f_ref, axis=1).mean(),
                          np.linalg.norm(f.sum(0) - f_ref.sum(0)) / np.linalg.norm(f_ref.sum(0)))
                flux = abs(e[-1] - q_ref) / abs(q_ref)
                return int(w['step'][n]), err, flux, d
        prev = e
    return None
def mpe_safe(seq, k):
    u = np.diff(seq, axis=0)
    c, *_ = np.linalg.lstsq(u[:k].T, -u[k], rcond=None)
    g = np.append(c, 1.0)
    s = g.sum()
    return (g[:, None] * seq[:k + 1]).sum(axis=0) / s
for case in ['paper', 'sc']:
    for t in sorted((base / case).iterdir()):
        if not (t / 'record.bin').exists(): continue
        for k in (2, 3):
            for agree in (2, 3):
                r = rule(case, t.name, k=k, agree=agree)
                print(case, t.name, f"k={k} agree={agree}", r if r is None else f"steps {r[0]} err {r[1]:.2e} flux {r[2]:.2e} d {r[3]:.1e}")
