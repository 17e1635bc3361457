"""Bundled scene scripts, one module per scene; importing this package registers them all.

:func:`reference.scripting.script_for` imports it the first time a tag is looked up, so a
scene such as ``assets/ParticleFountain.xml`` finds its script without any import by the user.
To add one: write ``my_scene.py`` with an ``@script("MyTag")`` callback and import it here.
"""
from massspring.reference.scripts import particle_fountain

__all__ = ["particle_fountain"]
