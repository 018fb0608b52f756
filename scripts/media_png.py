#!/usr/bin/env python3
"""Copies a PNG made by crater into media/ as a 64-colour palette PNG (the README's and the
reports' pictures must stay under 300 KB): media_png.py IN.png OUT.png [COLOURS]."""
import sys

from PIL import Image  # Debian python3-pil, installed with python3-matplotlib

source, target = sys.argv[1], sys.argv[2]
colours = int(sys.argv[3]) if len(sys.argv) > 3 else 64
Image.open(source).convert("RGB").quantize(colors=colours, method=Image.Quantize.MEDIANCUT).save(
    target, optimize=True)
