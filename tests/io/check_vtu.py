#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: debond authors
#
# Reads the files written by IoVtuWriter.ParaViewReadsParticlesBondsAndIndex
# with VTK's own XML reader (python3-vtk9) and checks counts and field values:
# if VTK reads them, ParaView does. The .pvd index is parsed as XML (VTK has
# no PVD reader outside ParaView) and every file it names must load.
# Usage: /usr/bin/python3 check_vtu.py FOLDER ; exit status 0 when all is well.
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

PARTICLES = 5  # keep in step with test_vtu_writer.cpp
VTK_VERTEX, VTK_LINE = 1, 3


def load(path):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        sys.exit(f"{path}: VTK reader error {reader.GetErrorCode()}")
    return reader.GetOutput()


def expect(cond, what):
    if not cond:
        sys.exit("check_vtu: " + what)


def check_particles(path):
    grid = load(path)
    expect(grid.GetNumberOfPoints() == PARTICLES, f"{path}: {grid.GetNumberOfPoints()} points")
    expect(grid.GetNumberOfCells() == PARTICLES, f"{path}: {grid.GetNumberOfCells()} cells")
    expect(all(grid.GetCellType(c) == VTK_VERTEX for c in range(PARTICLES)), "particle cells are not vertices")
    pd = grid.GetPointData()
    radius = pd.GetArray("radius")
    expect(radius is not None and radius.GetNumberOfComponents() == 1, "no radius")
    for k in range(PARTICLES):
        expect(radius.GetValue(k) == 1e-6 * (1 + 0.25 * k), f"radius[{k}] = {radius.GetValue(k)!r}")
        expect(grid.GetPoint(k) == (2e-6 * k, 0.5e-6 * k, 0.0), f"point {k} = {grid.GetPoint(k)}")
    vel = pd.GetArray("velocity")
    expect(vel.GetNumberOfComponents() == 3 and vel.GetTuple3(2) == (0.2, -0.4, 0.0), "velocity")
    group = pd.GetArray("group")
    expect(group.GetDataTypeAsString() == "int" and [group.GetValue(k) for k in range(PARTICLES)] == [0, 1, 0, 1, 0], "group")
    stress = pd.GetArray("stress")
    expect(stress.GetNumberOfComponents() == 3 and stress.GetTuple3(1) == (-1e6, 2e6, 3e5), "stress")
    expect(stress.GetComponentName(2) == "xy", "stress component names")
    expect(pd.GetArray("spin").GetValue(3) == 30.0, "extra field spin")
    time = grid.GetFieldData().GetArray("TimeValue")
    expect(time is not None and time.GetNumberOfTuples() == 1, "TimeValue")


def check_bonds(path):
    grid = load(path)
    expect(grid.GetNumberOfPoints() == PARTICLES, f"{path}: points")
    expect(grid.GetNumberOfCells() == PARTICLES - 1, f"{path}: {grid.GetNumberOfCells()} cells")
    for c in range(PARTICLES - 1):
        cell = grid.GetCell(c)
        expect(cell.GetCellType() == VTK_LINE, "bond cells are not lines")
        expect((cell.GetPointId(0), cell.GetPointId(1)) == (c, c + 1), f"bond {c} endpoints")
    cd = grid.GetCellData()
    expect([cd.GetArray("kind").GetValue(c) for c in range(4)] == [0, 1, 2, 0], "kind")
    expect([cd.GetArray("state").GetValue(c) for c in range(4)] == [0, 0, 0, 2], "state")
    force = cd.GetArray("force")
    expect(force.GetDataTypeAsString() == "double", "force type")
    expect([force.GetValue(c) for c in range(4)] == [-0.0, -0.5, -1.0, -1.5], "force")


def main():
    folder = sys.argv[1]
    root = ET.parse(os.path.join(folder, "run.pvd")).getroot()
    expect(root.tag == "VTKFile" and root.get("type") == "Collection", "pvd root")
    sets = root.find("Collection").findall("DataSet")
    expect(len(sets) == 4, f"pvd has {len(sets)} datasets")
    expect(sorted({float(s.get("timestep")) for s in sets}) == [0.0, 1e-6], "pvd timesteps")
    for s in sets:
        path = os.path.join(folder, s.get("file"))
        (check_particles if s.get("part") == "0" else check_bonds)(path)
    print("check_vtu: ok,", len(sets), "files")


if __name__ == "__main__":
    main()
