import helper  # Python 2: pkg/helper.py, beside this file
from helper import VALUE


def answer():
    return [helper.VALUE, VALUE]
