"""Closed loop: scenarios, the SUMO world, victim, adversary, metrics, recording."""
