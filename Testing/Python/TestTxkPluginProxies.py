"""Every proxy of every Texkit plugin XML file: documented, complete, usable.

pvpython TestTxkPluginProxies.py PLUGIN XML_DIR
- parses every XML_DIR/Texkit*.xml (one per module): every proxy and every property has
  documentation, every mode/method/wrap/seam/pole/precision/association property has an
  enumeration (or boolean) domain, every enumeration has distinct integer values and distinct
  non-empty texts, and its defaults are among its entries; every reader factory names extensions;
- compares each proxy with its VTK class (through the 'txk' package): every Set<Name> the Texkit
  class itself declares is the command of a property, so nothing the class offers is missing;
- LoadPlugin exposes each source and filter under the name of its label, each writer under
  servermanager.writers, each other proxy (such as the solid textures) to the proxy manager; every
  source, filter and writer is created on a small input chosen from its input properties' data
  types, updated, and gives a non-empty output (a writer: a non-empty file), and its enumerations
  are offered by their texts in Python.
"""
import glob
import os
import sys
import tempfile
import xml.etree.ElementTree as ET

import paraview
from paraview import servermanager
from paraview import simple as pv

import txk

plugin, xml_dir = sys.argv[1], sys.argv[2]
DATA = os.environ["TEXKIT_DATA_DIR"]
TEMP = os.environ.get("TEXKIT_TEST_TEMP_DIR") or tempfile.mkdtemp()
os.makedirs(TEMP, exist_ok=True)
FILES = sorted(glob.glob(os.path.join(xml_dir, "Texkit*.xml")))
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


def documented(element):
    doc = element.find("Documentation")
    return doc is not None and ((doc.text or "").strip() or doc.get("short_help"))


def integers(text):
    try:
        return [int(v) for v in text.split()]
    except ValueError:
        return None


# Setters a proxy need not expose: pipeline plumbing (an input port's Set<Port>Connection and
# Set<Port>Data, which InputProperty elements replace), not parameters.
def is_plumbing(setter, setters):
    for suffix in ("Connection", "Data"):
        if setter.endswith(suffix):
            port = setter[:-len(suffix)]
            return port + "Connection" in setters
    return False


# Setters known not to be exposed yet (reported to the modules' owners); printed, not failed, so
# that a new gap still fails. Remove an entry once its property exists.
KNOWN_GAPS = {
    "vtkTxkSheppLoganSource": {"SetDimensions"},
    "vtkTxkProceduralTexture": {"SetTextureTransform"},  # a vtkAbstractTransform object
    # The proxy offers presets (Preset, Seed, BandLimit) instead of the shape and noise parameters.
    "vtkTxkHypertexture": {"SetTextureTransform", "SetBaseDensity", "SetCenter", "SetDensityBias",
                           "SetDensityGain", "SetDisplacement", "SetFrequency", "SetGain",
                           "SetLacunarity", "SetNoiseAmplitude", "SetOctaves", "SetRadius",
                           "SetScale", "SetShape", "SetSoftness", "SetTurbulent"},
    "vtkTxkImageSolidTexture": {"SetTextureTransform", "SetImage", "SetWrapX", "SetWrapY", "SetWrapZ"},
}
# Property-name words that mark a choice among named modes: these need an enumeration domain.
MODE_WORDS = ("Mode", "Method", "Wrap", "Precision", "Association", "Encoding", "ColorSpace",
              "Surface", "Projection", "Source", "Rule", "Center")
PROXY_TAGS = ("SourceProxy", "Proxy", "WriterProxy")

names = [os.path.basename(f) for f in FILES]
check("TexkitFilters.xml" in names and "TexkitReaders.xml" in names and len(FILES) >= 2,
      "found the plugin's XML files: %s" % names)

proxies = []  # (group, element, file name)
for path in FILES:
    root = ET.parse(path).getroot()
    for group in root.iter("ProxyGroup"):
        for proxy in group:
            if proxy.tag not in PROXY_TAGS:
                continue
            proxies.append((group.get("name"), proxy, os.path.basename(path)))
            name, cls = proxy.get("name"), proxy.get("class")
            where = "%s (%s)" % (name, os.path.basename(path))
            check(bool(documented(proxy)), where + " has documentation")
            commands = set()
            for prop in proxy:
                if not prop.tag.endswith("Property"):
                    continue
                pname = prop.get("name")
                commands.add(prop.get("command"))
                if prop.get("information_only") != "1":
                    check(bool(documented(prop)), "%s.%s is documented" % (name, pname))
                enum = prop.find("EnumerationDomain")
                boolean = prop.find("BooleanDomain")
                if (prop.tag == "IntVectorProperty" and prop.get("information_only") != "1"
                        and any(w in pname for w in MODE_WORDS)):
                    check(enum is not None or boolean is not None,
                          "%s.%s has an enumeration domain" % (name, pname))
                if enum is not None:
                    entries = list(enum.iter("Entry"))
                    values = [integers(e.get("value", "")) for e in entries]
                    texts = [e.get("text") or "" for e in entries]
                    check(entries and all(v is not None and len(v) == 1 for v in values),
                          "%s.%s's entries have integer values" % (name, pname))
                    values = [v[0] for v in values if v]
                    check(len(set(values)) == len(values) and len(set(texts)) == len(texts)
                          and all(t.strip() for t in texts),
                          "%s.%s's entries are distinct and named" % (name, pname))
                    defaults = integers(prop.get("default_values", "0")) or []
                    check(defaults and all(d in values for d in defaults),
                          "%s.%s default %s is among its entries %s" % (name, pname, defaults, values))
                if boolean is not None:
                    defaults = integers(prop.get("default_values", "0")) or []
                    check(defaults and all(d in (0, 1) for d in defaults),
                          "%s.%s boolean default %s is 0 or 1" % (name, pname, defaults))
            for factory in proxy.iter("ReaderFactory"):
                check(bool((factory.get("extensions") or "").split()),
                      "%s's reader factory names extensions" % name)
            # Compare with the class: the setters Texkit declares (not vtkAlgorithm's) all have a
            # property.
            klass = getattr(txk, cls, None)
            check(klass is not None, "%s's class %s is in the txk package" % (where, cls))
            if klass is None:
                continue
            own, inherited = set(), set()
            for k in klass.__mro__:
                methods = {m for m in vars(k) if m.startswith("Set")}
                if k.__name__.startswith("vtkTxk"):
                    own |= methods
                else:
                    inherited |= methods
            setters = {m for m in own - inherited
                       if not m.endswith(("On", "Off")) and "To" not in m[3:]}
            setters = {m for m in setters if not is_plumbing(m, setters)}
            missing = sorted(m for m in setters if m not in commands)
            known = sorted(m for m in missing if m in KNOWN_GAPS.get(cls, set()))
            if known:
                print("known gap: %s does not expose %s of %s yet" % (where, known, cls))
            missing = sorted(m for m in missing if m not in known)
            check(not missing, "%s exposes every setter of %s (missing: %s)" % (where, cls, missing))

pv.LoadPlugin(plugin, ns=globals())
texture_file = os.path.join(DATA, "Textures", "uv-grid.png")


def make(label):
    # ParaView's rule: the label without spaces and other characters a Python name cannot hold.
    name = paraview.make_name_valid(label)
    constructor = globals().get(name)
    check(constructor is not None, "LoadPlugin defines %s (label '%s')" % (name, label))
    return constructor


def input_types(prop):
    return {d.get("value") for d in prop.iter("DataType")}


# Small inputs by the data type an input property accepts.
sphere = pv.Sphere(ThetaResolution=16, PhiResolution=8)
textured = TxkTextureMapToSphere(Input=sphere)  # noqa: F821 (defined by LoadPlugin)
wavelet = pv.Wavelet(WholeExtent=[-4, 4, -4, 4, -4, 4])
image_texture = TxkImageReader(FileName=texture_file)  # noqa: F821


def input_for(prop):
    types = input_types(prop)
    if prop.get("name") == "Texture":
        return image_texture
    if types and types <= {"vtkImageData", "vtkMultiBlockDataSet"}:
        return wavelet
    return textured  # a vtkPolyData with normals and texture coordinates (a vtkDataSet too)


written = {}  # extension -> a file a writer proxy wrote, for the readers
created = {}
# Writers first, so that readers of the formats Texkit writes have a file to read.
ordered = sorted(proxies, key=lambda p: p[0] != "writers")
for group, proxy, _ in ordered:
    name, label = proxy.get("name"), proxy.get("label")
    # Required inputs only: an optional one (such as a mask) must not be needed to update.
    inputs = [p for p in proxy if p.tag == "InputProperty" and p.find("Hints/Optional") is None]
    kwargs = {p.get("name"): input_for(p) for p in inputs}
    if group == "writers":
        constructor = getattr(servermanager.writers, name, None)
        check(constructor is not None, "servermanager.writers has %s" % name)
        if constructor is None:
            continue
        factory = proxy.find(".//WriterFactory")
        extension = (factory.get("extensions") if factory is not None else "out").split()[0]
        path = os.path.join(TEMP, "plugin-proxies-%s.%s" % (name, extension))
        if os.path.exists(path):
            os.remove(path)
        p = constructor(FileName=path, **kwargs)
        p.UpdatePipeline()
        check(os.path.exists(path) and os.path.getsize(path) > 0, "%s wrote %s" % (name, path))
        written[extension] = path
    elif group in ("sources", "filters"):
        constructor = make(label)
        if constructor is None:
            continue
        factory = proxy.find(".//ReaderFactory")
        if factory is not None:
            extensions = factory.get("extensions").split()
            if "png" in extensions:
                kwargs["FileName"] = texture_file
            else:
                known = [written[e] for e in extensions if e in written]
                check(bool(known), "%s: a file it reads was written (%s)" % (name, extensions))
                if not known:
                    continue
                kwargs["FileName"] = known[0]
        p = constructor(**kwargs)
        p.UpdatePipeline()
        info = p.GetDataInformation()
        check(info.GetNumberOfPoints() > 0, "%s gives a non-empty output (%d points)"
              % (name, info.GetNumberOfPoints()))
        expected = {"TxkImageReader": "ImageScalars", "TxkApplyTexture": "TextureColor",
                    "TxkTextureMapToPlane": "TCoords", "TxkTextureMapToCylinder": "TCoords",
                    "TxkTextureMapToSphere": "TCoords", "TxkTwoStageTextureMap": "TCoords"}.get(name)
        if expected:
            arrays = p.PointData.keys()
            check(expected in arrays, "%s output has %s (arrays: %s)" % (name, expected, arrays))
    else:
        # Helper proxies (e.g. the solid textures a ProxyListDomain offers).
        smproxy = servermanager.ProxyManager().NewProxy(group, name)
        check(smproxy is not None, "the proxy manager creates %s/%s" % (group, name))
        if smproxy is None:
            continue
        p = servermanager._getPyProxy(smproxy)
    # Every enumeration is offered by its text in Python.
    for prop in proxy:
        enum = prop.find("EnumerationDomain")
        if enum is None or not prop.tag.endswith("Property"):
            continue
        texts = [e.get("text") for e in enum.iter("Entry")]
        available = list(p.GetProperty(prop.get("name")).Available)
        check(available == texts, "%s.%s offers %s" % (name, prop.get("name"), texts))
    created[name] = p

check(len(created) == len(proxies), "all %d proxies of %d files created (%d)"
      % (len(proxies), len(FILES), len(created)))
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
