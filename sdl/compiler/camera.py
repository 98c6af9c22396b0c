"""camera { ... } to a ``CameraSpec`` (``sdl.camera`` applies POV-Ray's order)."""
from __future__ import annotations

from tracer import Solid, Transform
from tracer.instance import Instance
from tracer.mesh_camera import CameraMesh
from tracer.normals import NO_PATTERN

from ..camera import CameraSpec
from ..errors import SceneError
from .objects import _warn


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
                    if name == "mesh_camera":
                        spec.camera_type = "mesh_camera"
        try:
            spec.build()                    # report an impossible camera here, at its keyword
        except ValueError as e:
            raise SceneError.at(keyword, str(e)) from None
        return spec

    def _cam_kind(kind):
        def rule(self, c):
            return "camera_type", kind
        return rule

    cam_perspective, cam_orthographic = _cam_kind("perspective"), _cam_kind("orthographic")

    cam_fisheye, cam_ultra_wide_angle = _cam_kind("fisheye"), _cam_kind("ultra_wide_angle")

    cam_omnimax, cam_panoramic = _cam_kind("omnimax"), _cam_kind("panoramic")

    cam_spherical = _cam_kind("spherical")

    def _cam_vector(name):
        def rule(self, c):
            return name, self.vec3(c, 0, f"a vector for {name}")
        return rule

    cam_location, cam_look_at = _cam_vector("location"), _cam_vector("look_at")

    cam_right, cam_up = _cam_vector("right"), _cam_vector("up")

    cam_sky, cam_direction = _cam_vector("sky"), _cam_vector("direction")

    cam_focal_point = _cam_vector("focal_point")

    def cam_cylinder(self, c):
        number = int(self.num(c, 1, "a cylinder camera type"))
        if number not in (1, 2, 3, 4):
            raise SceneError.at(c[0], "Invalid cylinder camera type, valid are types 1 to 4.")
        return "camera_type", f"cylinder {number}"

    def cam_angle(self, c):
        return "angle", self.num(c, 0, "a float angle")

    def cam_angles(self, c):
        """``angle H, V`` (a spherical camera's; V defaults to half of H)."""
        h = self.num(c, 0, "a float angle")
        return "angles", (h, h / 2 if c[1] is None else self.num(c, 1, "a float angle"))

    def cam_aperture(self, c):
        return "aperture", self.num(c, 0, "a float aperture")

    def cam_blur_samples(self, c):
        """``blur_samples [min,] max`` (one count: the most, with no least), checked as POV-Ray checks it."""
        first = self.num(c, 0, "a number of blur samples")
        if first <= 0:
            self.fail(0, "Illegal number of focal blur samples.")
        most = 0 if c[1] is None else int(self.num(c, 1, "a number of blur samples"))
        if most == 0:
            return "blur_samples", (0, int(first))
        if first > most:
            self.fail(0, "Focal blur samples minimum must not be larger than maximum.")
        return "blur_samples", (first, most)

    def cam_confidence(self, c):
        value = self.num(c, 0, "a float confidence")
        if not 0.0 < value < 1.0:
            _warn(self.token(0), "Illegal confidence value. Default is used.")
            return None
        return "confidence", value

    def cam_variance(self, c):
        value = self.num(c, 0, "a float variance")
        if not 0.0 <= value <= 1.0:
            _warn(self.token(0), "Illegal variance value. Default is used.")
            return None
        return "variance", value

    def cam_bokeh(self, c):
        """``bokeh { pigment { } }``: the aperture's shape (POV-Ray's default pigment under it; no
        pigment, no bokeh)."""
        return "bokeh", None if c[0] is None else c[0].apply(Solid((0, 0, 0)))

    def cam_normal(self, c):
        normal = c[0].apply(None)
        return "normal", None if normal is None or normal.kind == NO_PATTERN else normal

    def cam_mesh_camera(self, c):
        """``mesh_camera { rays_per_pixel distribution [max_distance] mesh { } ... [smooth] }``, checked as
        POV-Ray checks it; the meshes' triangles as written (``tracer/mesh_camera.py``); a maximum
        distance of 0 (or below POV-Ray's epsilon) is none."""
        rays = int(self.num(c, 0, "a number of rays per pixel"))
        if rays == 0:
            self.fail(0, "Rays per pixel may not be 0")
        method = int(self.num(c, 1, "a distribution method"))
        if not 0 <= method <= 3:
            self.fail(1, "Unrecognized distribution method")
        if method in (2, 3) and rays != 1:
            self.fail(0, "Rays per pixel must be 1 for distribution method #2 or #3")
        max_distance = 0.0 if c[2] is None else self.num(c, 2, "a maximum ray distance")
        meshes = [(k, m) for k, m in enumerate(c[3:], 3) if m is not None and m != "smooth"]
        if c[-1] == "smooth" and method != 3:
            self.fail(len(c) - 1, "Smooth can only be used with distribution method #3")
        if method == 0 and rays > len(meshes):
            self.fail(0, "Rays per pixel must be <= number of meshes for distribution method #0")
        if method == 3 and len(meshes) > 1:
            _warn(self.token(meshes[1][0]), "Additional meshes after the first are ignored for distribution method #3")
        smooth = c[-1] == "smooth"          # the first mesh's faces blend their vertex normals
        return "mesh_camera", (rays, method, [self._camera_mesh(k, m, smooth and j == 0)
                                              for j, (k, m) in enumerate(meshes)], max_distance)

    def mesh_camera_smooth(self, c):
        return "smooth"

    def _camera_mesh(self, k, node, smooth=False) -> CameraMesh:
        """A mesh camera's mesh: its triangles as written and its transform (through the copies of a declared one)."""
        outer = []
        while isinstance(node, Instance):
            outer.append(node.transform)
            node = node.target
        triangles = getattr(node, "declared_triangles", None)
        if triangles is None:
            self.fail(k, "a mesh_camera takes mesh or mesh2 objects")
        transform = node.transform
        for t in reversed(outer):
            transform = transform.then(t)
        vertices, exact, faces, uv, normals, normal_faces = triangles
        if smooth and (normals is None or (normal_faces < 0).any()):
            self.fail(k, "smooth in a mesh_camera needs vertex normals on every face (POV-Ray reads no normal for "
                         "a flat one)")
        return CameraMesh.from_triangles(vertices, exact, faces, uv, transform=transform,
                                         smooth=(normals, normal_faces) if smooth else None)
