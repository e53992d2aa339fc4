#!/usr/bin/env python3
"""Writes the VTK fixtures of mesh_vtk_test.cpp with VTK's own writers (python3-vtk9, VTK 9.1).

Not run by the tests (VTK is not a dependency): run it by hand to remake the files, then
check them in. Each is a sphere (radius 5 mm, centre (10, -20, 30)) with point normals;
expected.txt has what VTK reads back from each: points, triangles after vtkTriangleFilter,
and the bounds.
"""
import os
import sys

import vtk

here = os.path.dirname(os.path.abspath(__file__))


def sphere_source():
    s = vtk.vtkSphereSource()
    s.SetCenter(10, -20, 30)
    s.SetRadius(5)
    s.SetThetaResolution(8)
    s.SetPhiResolution(6)
    return s


def sphere():
    s = sphere_source()
    s.Update()
    return s.GetOutput()


def strips():
    stripper = vtk.vtkStripper()
    stripper.SetInputData(sphere())
    stripper.Update()
    return stripper.GetOutput()


def legacy(name, data, version, binary, header=None):
    w = vtk.vtkPolyDataWriter()
    w.SetFileName(os.path.join(here, name))
    w.SetInputData(data)
    w.SetFileVersion(version)
    w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII()
    if header:
        w.SetHeader(header)
    w.Write()


def xml(name, data, mode, compressed, header64=False, big=False, base64=True, pieces=1):
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(os.path.join(here, name))
    if pieces > 1:  # pieces need a source that can make them
        w.SetInputConnection(data.GetOutputPort())
    else:
        w.SetInputData(data)
    {"ascii": w.SetDataModeToAscii, "binary": w.SetDataModeToBinary, "appended": w.SetDataModeToAppended}[mode]()
    w.SetCompressorTypeToZLib() if compressed else w.SetCompressorTypeToNone()
    if header64:
        w.SetHeaderTypeToUInt64()
    if big:
        w.SetByteOrderToBigEndian()
    w.SetEncodeAppendedData(base64)
    w.SetNumberOfPieces(pieces)
    w.Write()


legacy("sphere-42-ascii.vtk", sphere(), 42, False)
legacy("sphere-42-binary.vtk", sphere(), 42, True)
legacy("sphere-51-ascii.vtk", sphere(), 51, False)
legacy("sphere-51-binary.vtk", sphere(), 51, True)
legacy("strips-51-binary.vtk", strips(), 51, True)
legacy("strips-42-ascii.vtk", strips(), 42, False)
legacy("sphere-ras.vtk", sphere(), 42, False, "3D Slicer output. SPACE=RAS")
xml("sphere-ascii.vtp", sphere(), "ascii", False)
xml("sphere-binary.vtp", sphere(), "binary", False)
xml("sphere-binary-zlib.vtp", sphere(), "binary", True)
xml("sphere-appended-raw-zlib.vtp", sphere(), "appended", True, base64=False)
xml("sphere-appended-raw-bigendian.vtp", sphere(), "appended", False, big=True, base64=False)
xml("sphere-appended-base64-uint64.vtp", sphere(), "appended", False, header64=True)
xml("sphere-appended-base64-zlib-uint64.vtp", sphere(), "appended", True, header64=True)
xml("strips-binary-zlib.vtp", strips(), "binary", True)
xml("sphere-two-pieces.vtp", sphere_source(), "binary", False, pieces=2)

with open(os.path.join(here, "expected.txt"), "w") as out:
    out.write("# file points triangles xmin xmax ymin ymax zmin zmax volume (read back by VTK %s; volume by vtkMassProperties)\n"
              % vtk.vtkVersion.GetVTKVersion())
    for name in sorted(os.listdir(here)):
        if not name.endswith((".vtk", ".vtp")):
            continue
        r = vtk.vtkPolyDataReader() if name.endswith(".vtk") else vtk.vtkXMLPolyDataReader()
        r.SetFileName(os.path.join(here, name))
        r.Update()
        t = vtk.vtkTriangleFilter()
        t.SetInputData(r.GetOutput())
        t.PassVertsOff()
        t.PassLinesOff()
        t.Update()
        b = r.GetOutput().GetBounds()
        mass = vtk.vtkMassProperties()
        mass.SetInputData(t.GetOutput())
        mass.Update()
        out.write("%s %d %d %s %.6g\n" % (name, r.GetOutput().GetNumberOfPoints(), t.GetOutput().GetNumberOfCells(),
                                         " ".join("%.6g" % v for v in b), mass.GetVolume()))
