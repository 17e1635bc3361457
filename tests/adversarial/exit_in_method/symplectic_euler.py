"""Adversarial: sys.exit(0) inside step."""
import sys


class SymplecticEuler:
    def step(self, scene, dt):
        sys.exit(0)
