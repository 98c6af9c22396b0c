"""camera { ... } to a ``CameraSpec`` (``sdl.camera`` applies POV-Ray's order)."""
from __future__ import annotations

from tracer import Transform

from ..camera import CameraSpec
from ..errors import SceneError


class CameraRules:
    """The camera rules."""

    def camera(self, c):
        keyword, declared, items = c[0], c[1], c[2:]
        if declared is not None:
            spec = declared.data.copy()
            for i, item in enumerate(items, 2):
                if not isinstance(item, Transform):
                    self.fail(i, "only transforms may modify a declared camera")
                spec.transform = spec.transform.then(item)
        else:
            spec = CameraSpec()
            for item in items:
                if isinstance(item, Transform):
                    spec.transform = spec.transform.then(item)
                elif item is not None:
                    name, value = item
                    setattr(spec, name, value)
                    spec.given.add(name)
        try:
            spec.build()                    # report an impossible camera here, at its keyword
        except ValueError as e:
            raise SceneError.at(keyword, str(e)) from None
        return spec

    def cam_perspective(self, c):
        return "orthographic", False

    def cam_orthographic(self, c):
        return "orthographic", True

    def _cam_vector(name):
        def rule(self, c):
            return name, self.vec3(c, 0, f"a vector for {name}")
        return rule

    cam_location, cam_look_at = _cam_vector("location"), _cam_vector("look_at")

    cam_right, cam_up = _cam_vector("right"), _cam_vector("up")

    cam_sky, cam_direction = _cam_vector("sky"), _cam_vector("direction")

    def cam_cylinder(self, c):
        raise SceneError.at(c[0], f"the cylinder camera ('cylinder {self.num(c, 1):g}') is not "
                            "supported yet: povc renders perspective and orthographic cameras")

    def cam_spherical(self, c):
        raise SceneError.at(c[0], "the spherical camera is not supported yet: povc renders perspective and "
                            "orthographic cameras")

    def cam_angle(self, c):
        return "angle", self.num(c, 0, "a float angle")
