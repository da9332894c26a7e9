"""Texkit: surface and solid texturing for VTK.

Every class of Texkit's VTK modules, e.g.::

    import txk
    mapper = txk.vtkTxkTextureMapToPlane()
"""
import importlib as _importlib
import pkgutil as _pkgutil

# One wrapped extension module per Texkit VTK module (vtkTxkFiltersTexture, vtkTxkIOImage, ...): the
# package exposes the classes of every module that was built.
for _module in sorted(_pkgutil.iter_modules(__path__), key=lambda m: m.name):
    if _module.name.startswith("vtkTxk"):
        _wrapped = _importlib.import_module("." + _module.name, __name__)
        globals().update({_name: _value for _name, _value in vars(_wrapped).items()
                          if _name.startswith("vtk")})
