"""A scene the tracer cannot render as POV-Ray would: refused with a message naming the feature.

The scene compiler refuses most of what povc lacks at the statement that asks for it; a few
combinations only show once the whole scene is prepared (a flag on part of an object, a texture
shared between a subtracted and a plain placement).  Those raise :class:`Unsupported` with the
object's place in the scene file, so the command line reports them as it reports a scene error
(``FILE:LINE:COL: message``, exit status 1), never as a bug.
"""


class Unsupported(ValueError):
    """A feature or combination povc does not render yet; ``origin`` is ``FILE:LINE:COL`` or ''."""

    def __init__(self, message: str, origin: str = ""):
        super().__init__(f"{origin}: {message}" if origin else message)
        self.origin = origin
