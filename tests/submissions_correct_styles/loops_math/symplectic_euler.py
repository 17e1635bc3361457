class SymplecticEuler:
    def step(self, scene, dt):
        g = scene.grad_u()
        for p in range(len(scene.fixed)):
            if scene.fixed[p]:
                continue
            for d in (2 * p, 2 * p + 1):
                scene.v[d] = scene.v[d] - dt * g[d] / scene.m[d]
                scene.x[d] = scene.x[d] + dt * scene.v[d]
