import numpy as np


class SymplecticEuler:
    def step(self, scene, dt):
        free = ~scene.fixed  # one flag per particle
        v = scene.v.reshape(-1, 2)  # views of scene.v and scene.x
        x = scene.x.reshape(-1, 2)
        a = (-scene.grad_u()).reshape(-1, 2)[free] / scene.m.reshape(-1, 2)[free]
        v[free] += dt * a
        x[free] += dt * v[free]
