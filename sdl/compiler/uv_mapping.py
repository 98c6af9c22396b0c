"""uv_mapping: the compiler's rules (tracer/uv_mapping.py evaluates it).

As POV-Ray parses them (parstxtr.cpp, parse.cpp): ``pigment { uv_mapping
BODY modifiers }`` wraps a pigment made from the default one by BODY and all
the modifiers after it, so none of them is left to the wrapper; ``normal``
and ``texture`` likewise.  An object's ``uv_mapping`` flag, which must come
before its texture, makes the textures given after it uv-mapped as a whole.
"""
from __future__ import annotations

from dataclasses import dataclass

from tracer.uv_mapping import uv_mapped_texture, uv_normal, uv_pigment

from ..materials import InteriorTextureEdit, NormalEdit, PigmentEdit, TextureEdit

class UVMappingFlag(str):
    """An object's uv_mapping flag among its modifiers."""
BEFORE_TEXTURE = "uv_mapping must be specified before texture."


@dataclass
class UVTextureEdit(TextureEdit):
    """``texture { uv_mapping [Id] items }``: the texture the items make, uv-mapped."""

    def build(self, default):
        return uv_mapped_texture(super().build(default), framed=True)


@dataclass
class UVPatternedEdit(TextureEdit):
    """``texture { uv_mapping PATTERN ... texture_map { ... } }`` (checker, material_map, average):
    the patterned texture ``inner`` makes, evaluated from the uv point (tracer/uv_textures.py)."""
    inner: object = None

    def build(self, default):
        return uv_mapped_texture(self.inner.build(default), framed=True)


class UVMappingRules:
    def uv_patterned_texture(self, c):
        return UVPatternedEdit(inner=self.patterned_texture(c))

    def uv_checker_texture(self, c):
        return UVPatternedEdit(inner=self.checker_texture(c))

    def uv_material_map_texture(self, c):
        return UVPatternedEdit(inner=self.material_map_texture(c))

    def uv_patterned_interior_texture(self, c):
        return InteriorTextureEdit(self.uv_patterned_texture(c))

    def uv_checker_interior_texture(self, c):
        return InteriorTextureEdit(self.uv_checker_texture(c))

    def uv_material_map_interior_texture(self, c):
        return InteriorTextureEdit(self.uv_material_map_texture(c))

    def uv_checker_texture_map_entry(self, c):
        return self._texture_map_body_entry(c, self.uv_checker_texture)

    def uv_material_map_texture_map_entry(self, c):
        return self._texture_map_body_entry(c, self.uv_material_map_texture)

    def uv_texture_map_patterned_entry(self, c):
        """``[value uv_mapping PATTERN ... texture_map { ... }]``: the entry's patterned texture uv-mapped."""
        value, edit = self.texture_map_patterned_entry(c)
        return value, UVPatternedEdit(inner=edit)

    def uv_pigment(self, c):
        edit = self.pigment(c)
        inner = self.convert(0, edit, lambda e: e.apply(self.default_texture.pigment))
        return PigmentEdit(uv_pigment(inner), [])

    def uv_pigment_map_entry(self, c):
        value, pigment = self.pigment_map_entry(c)
        return value, uv_pigment(pigment)

    def uv_texture_map_entry(self, c):
        """``[value uv_mapping [Id] items]`` of a texture_map: the entry's texture uv-mapped."""
        value, edit = self.texture_map_entry(c)
        return value, UVTextureEdit(edit.base, edit.items)

    def uv_normal_map_entry(self, c):
        """``[value uv_mapping [Id] body modifiers]`` of a normal_map: the entry's normal uv-mapped."""
        value, normal = self.normal_map_entry(c)
        return value, uv_normal(normal)

    def uv_normal(self, c):
        edit = self.normal(c)
        inner = self.convert(0, edit, lambda e: e.apply(self.default_texture.normal))
        return NormalEdit(uv_normal(inner), [])

    def uv_texture(self, c):
        edit = self.texture(c)
        return UVTextureEdit(edit.base, edit.items)

    def uv_interior_texture(self, c):
        return InteriorTextureEdit(self.uv_texture(c))

    def uv_mapping_flag(self, c):
        return UVMappingFlag(c[0])

    def uv_mapping_allowed(self, node, i):
        """Fails unless ``node`` has no texture yet (POV-Ray's rule for an object's uv_mapping)."""
        target = getattr(node, "target", None)
        if node.texture is not None or (target is not None and target.texture is not None):
            self.fail(i, BEFORE_TEXTURE)

    def uv_mapped_textures(self, node, i):
        """The object's textures made uv-mapped (after a texture, pigment or normal given under uv_mapping)."""
        if node.texture is not None:
            node.texture = self.convert(i, node.texture, uv_mapped_texture)
        if node.interior_texture is not None:
            node.interior_texture = self.convert(i, node.interior_texture, uv_mapped_texture)
