"""Sphinx extension: latex (see the package docstring)."""


def setup(app):
    return {"parallel_read_safe": True, "parallel_write_safe": True}
