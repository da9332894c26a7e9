"""Texkit: surface and solid texturing for VTK.

Every class of Texkit's VTK modules, e.g.::

    import txk
    mapper = txk.vtkTxkTextureMapToPlane()
"""
from .vtkTxkFiltersTexture import *  # noqa: F401,F403
from .vtkTxkIOImage import *  # noqa: F401,F403
