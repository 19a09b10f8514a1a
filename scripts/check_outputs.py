#!/usr/bin/python3
"""Reads every output file the turgor programs wrote under DIR with a real reader.

    check_outputs.py [--readers ase,vtk] DIR...

  .xyz  ASE (python3-ase), the reference reader of extended XYZ: every frame must read, with
        positions of shape (n, 3) and n as the frame declares.
  .vtp  VTK's XML PolyData reader (python3-vtk9): every file must read without an error, with
        the points and per-point arrays the file declares.
  .pvd  parsed as XML; every dataset it lists must exist and read with VTK's .vtp reader.
Exit status 0 when everything read, 1 when a file was refused (each is named), 2 on bad usage,
77 when a requested reader's Python module is missing (ctest counts 77 as skipped).
"""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET

SKIP = 77


def xyz_frames(path):
    """The atom count each frame of an extended-XYZ file declares."""
    counts = []
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if not lines[i].strip():
            i += 1
            continue
        n = int(lines[i])
        counts.append(n)
        i += n + 2
    return counts


def check_xyz(path, problems):
    import ase.io
    counts = xyz_frames(path)
    try:
        frames = ase.io.read(path, index=":", format="extxyz")
    except Exception as e:  # the reader's own refusal, e.g. a wrong position shape
        problems.append(f"{path}: ASE refused it: {e}")
        return 0
    if len(frames) != len(counts):
        problems.append(f"{path}: ASE read {len(frames)} frames, the file has {len(counts)}")
    for k, (atoms, n) in enumerate(zip(frames, counts)):
        if atoms.positions.shape != (n, 3):
            problems.append(f"{path}: frame {k}: positions {atoms.positions.shape}, expected ({n}, 3)")
    return len(frames)


def check_vtp(path, problems):
    import vtk
    vtk.vtkObject.GlobalWarningDisplayOff()
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        problems.append(f"{path}: not well-formed XML: {e}")
        return
    piece = root.find("PolyData/Piece")
    if piece is None:
        problems.append(f"{path}: no PolyData/Piece element")
        return
    n = int(piece.get("NumberOfPoints"))
    names = [a.get("Name") for a in piece.findall("PointData/DataArray")]
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        problems.append(f"{path}: VTK's reader failed (error code {reader.GetErrorCode()})")
        return
    data = reader.GetOutput()
    if data.GetNumberOfPoints() != n:
        problems.append(f"{path}: VTK read {data.GetNumberOfPoints()} points, the file declares {n}")
    pd = data.GetPointData()
    for name in names:
        a = pd.GetArray(name)
        if a is None or a.GetNumberOfTuples() != n:
            problems.append(f"{path}: VTK did not read the point array '{name}' with {n} values")


def check_pvd(path, problems):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        problems.append(f"{path}: not well-formed XML: {e}")
        return 0
    sets = root.findall("Collection/DataSet")
    if not sets:
        problems.append(f"{path}: no DataSet in the collection")
    for d in sets:
        f = os.path.join(os.path.dirname(path), d.get("file"))
        if not os.path.exists(f):
            problems.append(f"{path}: lists {d.get('file')}, which does not exist")
        else:
            check_vtp(f, problems)
    return len(sets)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--readers", default="ase,vtk", help="comma-separated: ase, vtk")
    ap.add_argument("dirs", nargs="+")
    args = ap.parse_args()
    readers = set(args.readers.split(","))
    if not readers <= {"ase", "vtk"}:
        print(f"check_outputs: --readers: unknown reader in '{args.readers}' (ase, vtk)", file=sys.stderr)
        return 2
    module = {"ase": ("ase", "python3-ase"), "vtk": ("vtk", "python3-vtk9")}
    for r in sorted(readers):
        try:
            __import__(module[r][0])
        except ImportError:
            print(f"check_outputs: SKIP: no Python module '{module[r][0]}' (Debian {module[r][1]}); "
                  f"install it to check the files with this reader", file=sys.stderr)
            return SKIP
    problems = []
    files = {ext: sorted(f for d in args.dirs for f in glob.glob(os.path.join(d, "**", "*." + ext), recursive=True))
             for ext in ("xyz", "vtp", "pvd")}
    read = []
    if "ase" in readers:
        frames = sum(check_xyz(f, problems) for f in files["xyz"])
        read.append(f"{len(files['xyz'])} .xyz ({frames} frames) with ASE")
    if "vtk" in readers:
        for f in files["vtp"]:
            check_vtp(f, problems)
        listed = sum(check_pvd(f, problems) for f in files["pvd"])
        read.append(f"{len(files['vtp'])} .vtp and {len(files['pvd'])} .pvd ({listed} datasets) with VTK")
    wanted = (["xyz"] if "ase" in readers else []) + (["vtp"] if "vtk" in readers else [])
    if not any(files[e] for e in wanted):
        problems.append(f"no .{' or .'.join(wanted)} file under {' '.join(args.dirs)}")
    for p in problems:
        print(f"check_outputs: FAIL: {p}", file=sys.stderr)
    if problems:
        return 1
    print(f"check_outputs: ok: read {', '.join(read)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
