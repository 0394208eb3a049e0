"""``mpsframe export --vtk``: one VTK unstructured grid (.vtu) per frame plus a .pvd collection.

Points are 3-D with z = 0, each particle a vertex cell; point data are the frame's datasets,
2-D vectors (velocity) padded to three components.  Written with meshio.
"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from mpsframe.output.reader import Run


def export_vtk(run: Run, directory: str | Path) -> list[Path]:
    """Write ``DIR/RUN_NNNNNN.vtu`` for every frame and ``DIR/RUN.pvd``; returns the paths."""
    import meshio

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    stem = run.path.stem
    written, entries = [], []
    for index, name in enumerate(run.frame_names):
        frame = run.frame(index)
        position = frame["position"]
        n = position.shape[0]
        points = np.column_stack([position, np.zeros(n)])
        point_data = {}
        for key, values in frame.data.items():
            if key == "position" or values.shape[:1] != (n,):
                continue
            if values.ndim == 2 and values.shape[1] == 2:
                values = np.column_stack([values, np.zeros(n)])
            point_data[key] = values
        mesh = meshio.Mesh(points, [("vertex", np.arange(n).reshape(-1, 1))], point_data=point_data)
        path = directory / f"{stem}_{name}.vtu"
        mesh.write(path, file_format="vtu")
        written.append(path)
        entries.append((frame.time, path.name))
    pvd = directory / f"{stem}.pvd"
    lines = [
        '<?xml version="1.0"?>',
        '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
        "  <Collection>",
        *(
            f'    <DataSet timestep="{t!r}" group="" part="0" file={quoteattr(f)}/>'
            for t, f in entries
        ),
        "  </Collection>",
        "</VTKFile>",
        "",
    ]
    pvd.write_text("\n".join(lines))
    return [*written, pvd]
