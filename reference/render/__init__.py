"""Pictures, movies, plots and a browser player of reference simulations.

One module per concept:

- ``recording``: run a scene with the reference and keep frames at a video's frame rate
  (positions, the colours scripts may change, and finer samples for particle paths);
- ``viewport``: the world rectangle shown, fitted to a whole run, and world-to-pixel mapping;
- ``raster``: draw one frame with Pillow (discs, thick edges, paths, background, time);
- ``movie``: write frames as MP4 (imageio-ffmpeg's bundled ffmpeg), GIF, PNG or numbered PNGs;
- ``html_player``: one self-contained HTML file that plays a recording on a canvas;
- ``history`` and ``plot``: energies (and orbits) of one scene under several integrators;
- ``cli``: the ``massspring render`` and ``massspring plot`` commands; ``errors.RenderError`` is
  what they report as a user's mistake (exit status 2).

Pillow, imageio-ffmpeg and matplotlib come with the ``plot`` extra (``pip install ".[plot]"``);
they are imported only when needed, and ``extras.require`` says which extra to install.
"""
