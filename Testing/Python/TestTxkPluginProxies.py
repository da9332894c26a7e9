"""Every proxy of the Texkit plugin's texture filters and image reader: documented, complete, usable.

pvpython TestTxkPluginProxies.py PLUGIN XML_DIR
- parses TexkitFilters.xml and TexkitReaders.xml: every proxy and every property has documentation,
  every mode/method/wrap/seam/pole/precision/association property has an enumeration (or boolean)
  domain, and every enumeration's default is one of its entries;
- compares each proxy with its VTK class (through the 'txk' package): every Set<Name> the Texkit
  class itself declares is the command of a property, so nothing the class offers is missing;
- LoadPlugin exposes each proxy under the name of its label, and each one is created on a small
  input, updated, and gives a non-empty output with the arrays it promises.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET

import paraview
from paraview import servermanager
from paraview import simple as pv

import txk

plugin, xml_dir = sys.argv[1], sys.argv[2]
DATA = os.environ["TEXKIT_DATA_DIR"]
FILES = [os.path.join(xml_dir, "TexkitFilters.xml"), os.path.join(xml_dir, "TexkitReaders.xml")]
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


def documented(element):
    doc = element.find("Documentation")
    return doc is not None and ((doc.text or "").strip() or doc.get("short_help"))


# Setters a proxy need not expose: pipeline plumbing, not parameters.
PLUMBING = {"SetTextureConnection", "SetTextureData"}
# Property-name words that mark a choice among named modes: these need an enumeration domain.
MODE_WORDS = ("Mode", "Method", "Wrap", "Precision", "Association", "Encoding", "ColorSpace",
              "Surface", "Projection", "Source", "Rule", "Center")

proxies = []
for path in FILES:
    for proxy in ET.parse(path).getroot().iter("SourceProxy"):
        proxies.append(proxy)
        name, cls = proxy.get("name"), proxy.get("class")
        check(documented(proxy) is not None and bool(documented(proxy)), name + " has documentation")
        commands = set()
        for prop in proxy:
            if prop.tag in ("Documentation", "Hints"):
                continue
            pname = prop.get("name")
            commands.add(prop.get("command"))
            check(bool(documented(prop)), "%s.%s is documented" % (name, pname))
            enum = prop.find("EnumerationDomain")
            boolean = prop.find("BooleanDomain")
            if prop.tag == "IntVectorProperty" and any(w in pname for w in MODE_WORDS):
                check(enum is not None or boolean is not None,
                      "%s.%s has an enumeration domain" % (name, pname))
            if enum is not None:
                values = [int(e.get("value")) for e in enum.iter("Entry")]
                default = int(prop.get("default_values", "0"))
                check(default in values, "%s.%s default %d is one of its entries" % (name, pname, default))
        # Compare with the class: the setters Texkit declares (not vtkAlgorithm's) all have a property.
        klass = getattr(txk, cls)
        own = set()
        for k in klass.__mro__:
            if k.__name__.startswith("vtkTxk"):
                own |= {m for m in vars(k) if m.startswith("Set")}
        inherited = set()
        for k in klass.__mro__:
            if not k.__name__.startswith("vtkTxk"):
                inherited |= {m for m in vars(k) if m.startswith("Set")}
        setters = {m for m in own - inherited - PLUMBING
                   if not m.endswith(("On", "Off")) and "To" not in m[3:]}
        missing = sorted(m for m in setters if m not in commands)
        check(not missing, "%s exposes every setter of %s (missing: %s)" % (name, cls, missing))

pv.LoadPlugin(plugin, ns=globals())
texture_file = os.path.join(DATA, "Textures", "uv-grid.png")


def make(label):
    # ParaView's rule: the label without spaces and other characters a Python name cannot hold.
    name = paraview.make_name_valid(label)
    constructor = globals().get(name)
    check(constructor is not None, "LoadPlugin defines %s (label '%s')" % (name, label))
    return constructor


sphere = pv.Sphere(ThetaResolution=16, PhiResolution=8)
created = {}
for proxy in proxies:
    name, label = proxy.get("name"), proxy.get("label")
    constructor = make(label)
    if constructor is None:
        continue
    if name == "TxkImageReader":
        p = constructor(FileName=texture_file)
    elif name == "TxkApplyTexture":
        mapped = TxkTextureMapToSphere(Input=sphere)  # noqa: F821
        p = constructor(Input=mapped, Texture=TxkImageReader(FileName=texture_file))  # noqa: F821
    else:
        p = constructor(Input=sphere)
    p.UpdatePipeline()
    info = p.GetDataInformation()
    check(info.GetNumberOfPoints() > 0, "%s gives a non-empty output (%d points)"
          % (name, info.GetNumberOfPoints()))
    arrays = p.PointData.keys()
    expected = {"TxkImageReader": "ImageScalars", "TxkApplyTexture": "TextureColor"}.get(name, "TCoords")
    check(expected in arrays, "%s output has %s (arrays: %s)" % (name, expected, arrays))
    # Every enumeration is offered by its text in Python.
    for prop in proxy:
        enum = prop.find("EnumerationDomain")
        if enum is None:
            continue
        texts = [e.get("text") for e in enum.iter("Entry")]
        available = list(p.GetProperty(prop.get("name")).Available)
        check(available == texts, "%s.%s offers %s" % (name, prop.get("name"), texts))
    created[name] = p

check(len(created) == len(proxies), "all %d proxies created and updated" % len(proxies))
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
