"""povc's verifier: run real POV-Ray on a scene, render it with povc, diff the images.

Modules: ``options`` (POV-Ray command-line switches), ``povray`` (the cached
reference runner), ``depends`` (the files a scene references, for the cache
key), ``povc`` (the sdl + tracer side), ``images`` (reading and writing
pixels), ``metrics`` (difference statistics, FLIP, SSIM and verdicts),
``diff`` (``povc diff``: idiff's comparison of two image files),
``expectations`` (a scene's ``// povc:`` header), ``discover`` (which scenes
a suite runs), ``worker`` (povc in a child process with a time limit),
``suite`` (running and judging many scenes), ``report`` (``summary.json``
and ``index.html``), ``cli`` (the ``povc`` command).
"""
