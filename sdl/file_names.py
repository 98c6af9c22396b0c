"""The names POV-Ray 3.7 tries when a scene names a file of a type: an image, a font, a density file.

A scene may leave the extension out (``image_map { "wood" }``, ``height_field { tga "hills" }``):
POV-Ray then appends each extension of the file's type in turn, ``.png`` before ``.PNG``
(its ``FindFile``).  Where the name already ends in one of them, written exactly so, the
name itself is tried first; otherwise it is tried last.  Each name is looked for in the
scene's folder and then the library paths before the next name is tried.

An image's type is its keyword where one is given; else the one its extension names
(in any case), POV-Ray refusing an extension no image type has; a name without an
extension takes the output file type's (``+F``, ``Output_File_Type``; PNG by default),
as POV-Ray's Parse_Image does.
The tables are POV-Ray's data (``fileutil.cpp``), transcribed.
"""
from __future__ import annotations

import posixpath

# the extensions POV-Ray tries for each image type (keyword), in its order
IMAGE_EXTENSIONS = {
    "tga": (".tga", ".TGA"),
    "png": (".png", ".PNG"),
    "ppm": (".ppm", ".PPM"),
    "pgm": (".pgm", ".PGM"),
    "gif": (".gif", ".GIF"),
    "pot": (".gif", ".GIF"),          # Fractint's pot files are searched for as GIF files
    "iff": (".iff", ".IFF"),
    "jpeg": (".jpg", ".JPG", ".jpeg", ".JPEG"),
    "tiff": (".tif", ".TIF", ".tiff", ".TIFF"),
    "bmp": (".bmp", ".BMP"),
    "exr": (".exr", ".EXR"),
    "hdr": (".hdr", ".HDR"),
    "sys": (),                        # the system's own format: none on Unix
}
FONT_EXTENSIONS = (".ttf", ".TTF")
DENSITY_FILE_EXTENSIONS = (".df3", ".DF3")

# the image type of a name without an extension or a keyword, by the output file type
# (POV-Ray's +F letter): compressed Targa output reads Targa
OUTPUT_IMAGE_TYPES = {"N": "png", "T": "tga", "C": "tga", "J": "jpeg", "P": "ppm", "B": "bmp",
                      "E": "exr", "H": "hdr"}
DEFAULT_OUTPUT_FILE_TYPE = "N"


def extension(name: str) -> str:
    """The file name's extension as POV-Ray takes it: from the last '.' of its last part ('' if none)."""
    base = posixpath.basename(name.replace("\\", "/"))
    dot = base.rfind(".")
    return base[dot:] if dot >= 0 else ""


def image_type(name: str, keyword: str | None = None,
               output_file_type: str = DEFAULT_OUTPUT_FILE_TYPE) -> str:
    """The image type (a key of ``IMAGE_EXTENSIONS``) POV-Ray reads ``name`` as, in a render
    whose output file type is ``output_file_type`` (a +F letter); ValueError with POV-Ray's
    message where the extension names no image type."""
    if keyword:
        return "jpeg" if keyword == "jpg" else keyword
    ext = extension(name)
    if not ext:
        return OUTPUT_IMAGE_TYPES[output_file_type]
    lowered = ext.lower()
    for kind, extensions in IMAGE_EXTENSIONS.items():
        if kind != "pot" and lowered in (e.lower() for e in extensions):
            return kind
    raise ValueError("Could not determine valid image file type from extension.")


def names_tried(name: str, extensions) -> list[str]:
    """The names POV-Ray looks for, in order, for a file ``name`` of a type with these extensions."""
    ext = extension(name)
    appended = [name + e for e in extensions]
    if ext and ext in extensions:         # written exactly as one of the type's: itself first
        return [name, *appended]
    return [*appended, name]


def extensions_note(name: str, extensions) -> str:
    """What a 'cannot find' message adds where POV-Ray appended extensions first ('' where it did not)."""
    ext = extension(name)
    if not extensions or (ext and ext in extensions):
        return ""
    return f", even after trying to append {', '.join(extensions)}"

