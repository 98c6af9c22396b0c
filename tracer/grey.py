"""A colour's grey as POV-Ray weighs it (types.h): what filters, fog, patterns and lights read as
a colour's brightness."""
import numpy as np

GREY = np.array([0.297, 0.589, 0.114])      # red, green, blue
