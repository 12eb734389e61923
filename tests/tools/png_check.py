"""Checks that a file is a PNG with a picture in it."""
import os

import matplotlib.image
import numpy as np

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def assert_plot_png(path):
    """The file exists, starts with the PNG signature, decodes, is at least 200 x 200 pixels and
    is not one flat colour."""
    assert os.path.isfile(path), path
    with open(path, "rb") as stream:
        assert stream.read(8) == PNG_SIGNATURE, path
    pixels = matplotlib.image.imread(path)
    assert pixels.shape[0] >= 200 and pixels.shape[1] >= 200, (path, pixels.shape)
    assert float(np.std(pixels[..., :3])) > 0.01, path
