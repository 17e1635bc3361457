"""The reference mass-spring simulator: scenes, forces, integrators, trajectories.

Modules, one concept each: ``scene_file`` (reading scenes; ``scene_xml`` its numpy-free XML
layer), ``scene`` (live state), ``components`` (which class implements each part; building a
scene's forces), the forces (``spring_force``, ``gravitational_force``, ``drag_damping_force``,
``simple_gravity_force``), the integrators (``explicit_euler``, ``symplectic_euler``,
``linearized_implicit_euler``, ``implicit_euler``, with ``jacobian`` assembling their systems),
``simulation`` (the step loop; ``runs`` its settings and result), ``engines`` (faster
evaluation paths), ``tiny_scene`` and ``tiny_run`` (a tiny scene's whole ``simulate`` without
numpy), ``trajectory`` (.bin and .npz files), ``scripting`` and ``scripts`` (per-tag
callbacks), ``render`` (pictures, movies, plots) and ``cli``.
"""
