"""A small 3MF writer (3MF Core Specification 1.x): one named object per mesh, coloured with a
``<basematerials>`` group, all placed in the build.  Written here, with only the standard
library, because trimesh's own 3MF export needs networkx and lxml.

A 3MF file is a zip (OPC package) of ``[Content_Types].xml``, ``_rels/.rels`` and the model
``3D/3dmodel.model``.  The model declares ``unit="millimeter"`` (the 3MF default) and stores
coordinates unscaled, as given.
"""
from __future__ import annotations

import io
import zipfile
from typing import Sequence
from xml.sax.saxutils import quoteattr

import numpy as np

CONTENT_TYPES = """<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
 <Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
 <Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>
</Types>
"""

RELS = """<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
 <Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>
</Relationships>
"""

NS = "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"


def _rows(fmt: str, arr: np.ndarray) -> str:
    return "".join(fmt % tuple(r) for r in arr.tolist())


def _rgb(rgb: Sequence[int]) -> tuple[int, int, int]:
    return int(rgb[0]), int(rgb[1]), int(rgb[2])


def model_xml(meshes: Sequence[tuple[str, np.ndarray, np.ndarray, tuple[int, int, int]]]) -> str:
    """The ``3dmodel.model`` document for ``(name, vertices, faces, rgb)`` meshes."""
    colours: dict[tuple[int, int, int], int] = {}
    for _, _, _, rgb in meshes:
        colours.setdefault(_rgb(rgb), len(colours))
    out = [f'<?xml version="1.0" encoding="UTF-8"?>\n<model unit="millimeter" xml:lang="en-US" xmlns="{NS}">\n',
           " <metadata name=\"Application\">shapedsl</metadata>\n <resources>\n",
           '  <basematerials id="1">\n']
    for (r, g, b), _ in sorted(colours.items(), key=lambda kv: kv[1]):
        out.append(f'   <base name="#{r:02X}{g:02X}{b:02X}" displaycolor="#{r:02X}{g:02X}{b:02X}FF"/>\n')
    out.append("  </basematerials>\n")
    for k, (name, verts, faces, rgb) in enumerate(meshes):
        oid = k + 2
        pindex = colours[_rgb(rgb)]
        out.append(f'  <object id="{oid}" name={quoteattr(name)} type="model" pid="1" pindex="{pindex}">\n'
                   "   <mesh>\n    <vertices>\n")
        out.append(_rows('     <vertex x="%.9g" y="%.9g" z="%.9g"/>\n', np.asarray(verts, dtype=np.float64)))
        out.append("    </vertices>\n    <triangles>\n")
        out.append(_rows('     <triangle v1="%d" v2="%d" v3="%d"/>\n', np.asarray(faces, dtype=np.int64)))
        out.append("    </triangles>\n   </mesh>\n  </object>\n")
    out.append(" </resources>\n <build>\n")
    for k in range(len(meshes)):
        out.append(f'  <item objectid="{k + 2}"/>\n')
    out.append(" </build>\n</model>\n")
    return "".join(out)


def export_3mf(meshes: Sequence[tuple[str, np.ndarray, np.ndarray, tuple[int, int, int]]]) -> bytes:
    """A 3MF package (bytes) holding ``(name, vertices, faces, rgb)`` meshes as named objects."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.writestr("[Content_Types].xml", CONTENT_TYPES)
        z.writestr("_rels/.rels", RELS)
        z.writestr("3D/3dmodel.model", model_xml(meshes))
    return buf.getvalue()
