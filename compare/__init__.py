"""povc's verifier: run real POV-Ray on a scene, render it with povc, diff the images.

Modules: ``options`` (POV-Ray command-line switches), ``povray`` (the cached
reference runner), ``depends`` (the files a scene references, for the cache
key), ``povc`` (the sdl + tracer side), ``images`` (reading and writing
pixels), ``metrics`` (difference statistics and verdicts), ``cli`` (the
``povc`` command).
"""
