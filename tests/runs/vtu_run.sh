#!/usr/bin/env bash
# A run's ParaView series is read back by VTK itself: every file the PVD
# names loads, with one point per particle and the bond cells.
set -u
debond=$1; root=$2
# Exit 77 is ctest's skip (SKIP_RETURN_CODE in tests.cmake): counted as skipped, not passed.
if ! /usr/bin/python3 -c "import vtk" 2> /dev/null; then echo "python3-vtk9 missing: skipped"; exit 77; fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$debond" --threads 1 run "$root/tests/runs/microbond-coarse.toml" -o "$tmp/run" \
  --set stop.displacement=1e-6 --set output.vtu_every=3000 > /dev/null 2>&1 || { echo "run failed"; exit 1; }
/usr/bin/python3 - "$tmp/run" <<'PY'
import json, sys, xml.etree.ElementTree as ET
import vtk
run = sys.argv[1]
n = json.load(open(f"{run}/summary.json"))["particles"]
files = [d.get("file") for d in ET.parse(f"{run}/particles.pvd").getroot().iter("DataSet")]
assert len(files) >= 4, files
for f in files:
    r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(f"{run}/{f}"); r.Update()
    g = r.GetOutput()
    if f.startswith("particles"):
        assert g.GetNumberOfPoints() == n, (f, g.GetNumberOfPoints(), n)
        radius = g.GetPointData().GetArray("radius")
        assert radius is not None and 0.9e-6 < radius.GetRange()[0] <= radius.GetRange()[1] < 5e-6
    else:
        assert g.GetNumberOfCells() > 0 and g.GetCellData().GetArray("state") is not None, f
print(f"read {len(files)} VTU files back with VTK ({n} particles)")
PY
