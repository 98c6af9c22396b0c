"""The palette indices of a GIF image as POV-Ray 3.7's own reader finds them (gif.cpp, gifdecod.cpp).

A height field from a GIF takes its heights from the palette indices (index
* 256), and one from a Fractint ``pot`` file (a GIF twice as wide as its
picture) from the two halves: the left half's index the high byte, the right
half's the low byte of a 16-bit grey value.  POV-Ray decodes GIFs with its own
reader, which departs from the format in ways that change what a file reads
as, so povc follows it rather than a library:

* the global colour table holds 2^((flags & 15) + 1) entries (bit 3, the
  sort flag, counts as a size bit) and must be there;
* extension blocks are skipped (a graphic control block's transparency only
  sets a palette entry's alpha); the first image descriptor ends the search;
* the descriptor's own flags are not read (no local colour table, no
  interlacing: the picture's rows are taken in the order stored);
* the LZW decoder is Fractint's: a code beyond the table repeats the previous
  string, codes stop being added once the table is full (and then the
  previous code is no longer updated), pixels past the last row are an error,
  pixels never decoded stay index 0.
"""
from __future__ import annotations

import numpy as np

MAX_CODES = 4095


class GifError(ValueError):
    """A GIF file POV-Ray's reader refuses (its message)."""


class _Codes:
    """Variable-width LZW codes read from the image's data sub-blocks, low bits first."""

    def __init__(self, data: bytes, pos: int):
        self.data, self.pos = data, pos
        self.block = bytearray(257)
        self.next_byte = 0          # where in ``block`` the next byte is
        self.available = 0          # bytes left in the current block
        self.bits_left = 0
        self.current = 0
        self.size = 0

    def _read_byte(self) -> int:
        if self.pos >= len(self.data):
            return -1
        self.pos += 1
        return self.data[self.pos - 1]

    def _load_block(self) -> bool:
        self.next_byte = 0
        self.available = self._read_byte()
        if self.available < 0:
            return False
        for k in range(self.available):
            x = self._read_byte()
            if x < 0:
                return False
            self.block[k] = x
        return True

    def _take_byte(self) -> int:
        b = self.block[self.next_byte]          # (after an empty block: whatever the buffer held)
        self.next_byte += 1
        self.available -= 1
        return b

    def next(self) -> int:
        """The next code, or -1 at the end of the file."""
        if self.bits_left == 0:
            if self.available <= 0 and not self._load_block():
                return -1
            self.current = self._take_byte()
            self.bits_left = 8
        code = self.current >> (8 - self.bits_left)
        while self.size > self.bits_left:
            if self.available <= 0 and not self._load_block():
                return -1
            self.current = self._take_byte()
            code |= self.current << self.bits_left
            self.bits_left += 8
        self.bits_left -= self.size
        return code & ((1 << self.size) - 1)


def _decode(data: bytes, pos: int, width: int, height: int) -> np.ndarray:
    """The indices (height, width) of the LZW image data starting at ``pos`` (its code size byte)."""
    out = np.zeros(width * height, np.uint8)
    if pos >= len(data):
        raise GifError("Unexpected EOF while reading GIF file")
    size = data[pos]
    if size < 2 or size > 9:
        raise GifError("Bad code size in GIF file")
    codes = _Codes(data, pos + 1)
    clear, ending = 1 << size, (1 << size) + 1
    newcodes = ending + 1
    codes.size, top_slot, slot = size + 1, 1 << (size + 1), newcodes
    suffix = [0] * (MAX_CODES + 1)
    prefix = [0] * (MAX_CODES + 1)
    old = first = 0
    n, total = 0, width * height
    while True:
        c = codes.next()
        if c == ending:
            break
        if c < 0:
            raise GifError("Error while reading GIF file")
        if c == clear:
            codes.size, slot, top_slot = size + 1, newcodes, 1 << (size + 1)
            c = codes.next()
            while c == clear:
                c = codes.next()
            if c == ending:
                break
            if c < 0:
                raise GifError("Error while reading GIF file")
            if c >= slot:
                c = 0
            old = first = c
            if n == total:
                raise GifError("Extra data in GIF file")
            out[n] = c
            n += 1
            continue
        stack = []
        code = c
        if code >= slot:
            code = old
            stack.append(first)
        while code >= newcodes:
            stack.append(suffix[code])
            code = prefix[code]
        stack.append(code)
        if slot < top_slot:
            first = code
            suffix[slot], prefix[slot] = first, old
            slot += 1
            old = c
        if slot >= top_slot and codes.size < 12:
            top_slot <<= 1
            codes.size += 1
        for value in reversed(stack):
            if n == total:
                raise GifError("Extra data in GIF file")
            out[n] = value & 0xFF
            n += 1
    return out.reshape(height, width)


def gif_indices(data: bytes) -> np.ndarray:
    """The palette indices (rows, cols) of the first image of a GIF file's bytes, row 0 first."""
    if len(data) < 13:
        raise GifError("Cannot read GIF file header")
    if data[:3] != b"GIF":
        raise GifError("File is not in GIF format")
    if data[3] != ord("8") or data[4] not in (ord("7"), ord("9")) or not ord("A") <= data[5] <= ord("z"):
        raise GifError("Unsupported GIF version")
    if not data[10] & 0x80:
        raise GifError("Error in GIF color map")
    pos = 13 + 3 * (1 << ((data[10] & 0x0F) + 1))
    if pos > len(data):
        raise GifError("Cannot read GIF colormap")
    if data[9] & 0x40:          # (POV-Ray reads the interlace bit from the header's height)
        raise GifError("Interlacing in GIF image unsupported")
    while True:
        if pos >= len(data):
            raise GifError("Unexpected EOF reading GIF file")
        kind = data[pos]
        pos += 1
        if kind == ord(";"):
            raise GifError("Cannot find GIF image data block")
        if kind == ord("!"):
            label = data[pos] if pos < len(data) else -1
            pos += 1
            if label == 0xF9:
                length = data[pos] if pos < len(data) else -1
                pos += 1
                if length <= 0:
                    continue
                pos += length
            while True:
                length = data[pos] if pos < len(data) else -1
                pos += 1
                if length <= 0:
                    break
                pos += length
            if pos > len(data):
                raise GifError("Unexpected EOF reading GIF file")
            continue
        if kind != ord(","):
            raise GifError("Cannot find GIF image data block")
        if pos + 9 > len(data):
            raise GifError("Unexpected EOF reading GIF file")
        width = data[pos + 4] | (data[pos + 5] << 8)
        height = data[pos + 6] | (data[pos + 7] << 8)
        return _decode(data, pos + 9, width, height)


def pot_values(data: bytes) -> np.ndarray:
    """A Fractint pot file's 16-bit values (rows, cols): the left half's indices high, the right half's low."""
    indices = gif_indices(data).astype(np.int64)
    if indices.shape[1] % 2:
        raise GifError("Invalid width for POT file")
    half = indices.shape[1] // 2
    return (indices[:, :half] << 8) | indices[:, half:]
