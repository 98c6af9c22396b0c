"""height_field { ... } and julia_fractal { ... }: the compiler's rules for them.

height_field: ``gif|tga|png|pgm|ppm|jpeg|tiff|bmp|exr|hdr "file"`` (or a bare file name, its type
from the extension) or ``function W, H { f }``; ``smooth``,
``water_level w``, ``hierarchy [on|off]`` (accepted, it changes nothing
visible), then the usual object modifiers.  The file is looked for in the
scene's folder, then the library paths (+L), as POV-Ray does.

julia_fractal: the 4D parameter, ``quaternion | hypercomplex``, a function
keyword (``sqr`` by default), ``max_iteration n`` (20), ``precision p``
(20), ``slice <4D>, d`` (<0, 0, 0, 1>, 0).  Algebra/function pairs that
tracer.shapes.julia does not implement are reported at the keyword.
"""
from __future__ import annotations

from tracer.functions.pigment import PigmentFunction
from tracer.height_images import REFUSED, heights_from_colors, heights_from_image
from tracer.shapes.height_field import HeightField, heights_from_function
from tracer.shapes.julia import JuliaFractal, UnsupportedFractal

from ..checks import JULIA_MAX_ITERATION
from ..file_names import IMAGE_EXTENSIONS, image_type
from ..functions import float_function
from ..limits import exceeded
from ..values import to_vector
from .julia_inversion import set_up_julia


class ShapeItem(dict):
    """Constructor arguments set by one item of a height_field or julia_fractal."""


class HeightFieldRules:
    # ------------------------------------------------------------ height_field
    def height_field(self, c):
        keyword, source, parts = c[0], c[1], c[2:]
        settings, mods = {}, []
        for i, part in enumerate(parts, 2):
            if isinstance(part, ShapeItem):
                settings.update(part)
            elif part is not None:
                mods.append((i, part))
        try:
            node = HeightField(source, origin=self.origin(keyword), **settings)
        except ValueError as e:
            self.fail(1, str(e))
        return self.apply_mods_at(node, mods)

    def hf_type(self, c):
        return str(c[0])

    hf_pot = hf_type

    def hf_image(self, c):
        keyword = str(c[0]) if len(c) > 1 else None
        if keyword in REFUSED:
            self.fail(0, REFUSED[keyword])
        name = c[-1]
        if not isinstance(name, str):
            self.fail(len(c) - 1, "expected the height field image's file name")
        kind = self.convert(len(c) - 1, name, image_type, keyword,      # as POV-Ray: the extensions of it appended
                            self.output_file_type)
        path = self.data_file(len(c) - 1, name, "height field image", IMAGE_EXTENSIONS[kind])
        try:
            return heights_from_image(path, kind)
        except (ValueError, OSError) as e:
            self.fail(len(c) - 1, str(e))

    def hf_function(self, c):
        width = self.num(c, 1, "a float width")
        height = self.num(c, 2, "a float height")
        if not (width * height <= self.limits.array_elements):
            self.fail(1, exceeded(f"a height_field function grid of {width:g} x {height:g} is too large",
                                  "array_elements", self.limits.array_elements))
        fn = c[3].data
        if isinstance(fn, PigmentFunction):      # POV-Ray makes a colour image of it, then heights
            try:
                return heights_from_colors(fn.colors, width, height)
            except ValueError as e:
                self.fail(1, str(e))
        fn = self.convert(3, fn, float_function)
        return heights_from_function(fn, width, height)

    def hf_smooth(self, c):
        return ShapeItem(smooth=True)

    def hf_water_level(self, c):
        return ShapeItem(water_level=self.num(c, 0, "a float water_level"))

    def hf_hierarchy(self, c):
        return None

    # ------------------------------------------------------------ julia_fractal
    def julia_fractal(self, c):
        keyword, parts = c[0], c[2:]
        settings = {"c": self.convert(1, c[1], to_vector, 4, "a 4D vector")}
        mods = []
        func_index = None
        for i, part in enumerate(parts, 2):
            if isinstance(part, ShapeItem):
                if "function" in part:
                    func_index = i
                settings.update(part)
            else:
                mods.append((i, part))
        try:
            node = JuliaFractal(origin=self.origin(keyword), **settings)
        except UnsupportedFractal as e:
            self.fail(func_index if func_index is not None else 0, str(e))
        except ValueError as e:
            self.fail(0, str(e))
        node = self.apply_mods_at(node, mods)
        set_up_julia(node)          # POV-Ray's set-up after the block clears an inverse given in it
        return node

    def julia_quaternion(self, c):
        return ShapeItem(algebra="quaternion")

    def julia_hypercomplex(self, c):
        return ShapeItem(algebra="hypercomplex")

    def julia_func(self, c):
        return str(c[0])

    def julia_function(self, c):
        return ShapeItem(function=c[0])

    def julia_pwr(self, c):
        return ShapeItem(function="pwr")

    def julia_max_iteration(self, c):
        n = self.num(c, 0, "a float max_iteration")
        if not n <= JULIA_MAX_ITERATION:
            self.fail(0, f"julia_fractal max_iteration {n:g} is more than povc supports "
                         f"({JULIA_MAX_ITERATION}: each ray keeps its whole orbit)")
        return ShapeItem(max_iteration=n)

    def julia_precision(self, c):
        return ShapeItem(precision=self.num(c, 0, "a float precision"))

    def julia_slice(self, c):
        return ShapeItem(slice=self.convert(0, c[0], to_vector, 4, "a 4D slice vector"),
                         slice_distance=self.num(c, 1, "a float slice distance"))
