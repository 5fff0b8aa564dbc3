"""TA4TP and its baselines: objective, constraints C_n, projection, optimisers, targets,
offline evaluation (``python -m attacks.evaluate``). Knows nothing of SUMO.

Entry points: :func:`attacks.constraints.build_constraints`,
:class:`attacks.ta4tp.AttackProblem`, :class:`attacks.ta4tp.AttackConfig`,
:func:`attacks.ta4tp.ta4tp`; see ``docs/attack.md``.
"""
