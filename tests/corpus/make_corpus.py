#!/usr/bin/env python3
"""Writes the hostile input files of the bad-input corpus (tests/corpus/data/).

Each file is small and carries one defect a real file can have: a header whose sizes overflow
or claim more than the file holds, NaN or zero spacings, absurd offsets or patterns, meshes with
NaN vertices, bad face indices or huge counts, truncated files. The committed files are the
output of this script; rerun it after changing a case (python3 tests/corpus/make_corpus.py).
"""
import gzip
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "data")


def put(name, data):
    with open(os.path.join(DATA, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def nrrd(fields, payload=b"", t="float"):
    head = "NRRD0004\ntype: %s\ndimension: 3\nendian: little\n" % t + fields + "\n"
    return head.encode() + payload


def nifti(dim=(3, 2, 2, 2), datatype=2, bitpix=8, pixdim=(1, 1, 1), vox_offset=352.0, data=b"\0" * 8):
    h = bytearray(352)
    struct.pack_into("<i", h, 0, 348)
    d = list(dim) + [1] * (8 - len(dim))
    struct.pack_into("<8h", h, 40, *d)
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1, *pixdim, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, vox_offset)
    struct.pack_into("<f", h, 112, 1.0)
    h[344:348] = b"n+1\0"
    return bytes(h) + data


def main():
    os.makedirs(DATA, exist_ok=True)
    # NRRD
    # 2^32 × 2^32 × 16 wraps to 0 voxels in 64-bit arithmetic: a header-only file "matched" it.
    put("nrrd_overflow.nrrd", nrrd("sizes: 4294967296 4294967296 16\nencoding: raw\n"))
    put("nrrd_claims_1000cubed.nrrd", nrrd("sizes: 1000 1000 1000\nencoding: raw\n", b"\0" * 16384))
    put("nrrd_gzip_claims.nrrd", nrrd("sizes: 1000 1000 1000\nencoding: gzip\n", gzip.compress(b"\0" * 16384, mtime=0)))
    put("nrrd_spacing_nan.nrrd", nrrd("sizes: 2 2 2\nspacings: 1 nan 1\nencoding: raw\n", b"\0" * 32))
    put("nrrd_spacing_zero.nrrd", nrrd("sizes: 2 2 2\nspacings: 1 1 0\nencoding: raw\n", b"\0" * 32))
    put("nrrd_datafile_range.nhdr", nrrd("sizes: 2 2 2\nencoding: raw\ndata file: s.%d 1 2000000000 1\n"))
    put("nrrd_datafile_width.nhdr", nrrd("sizes: 2 2 3\nencoding: raw\ndata file: s.%0999999999d 1 3 1\n"))
    put("nrrd_truncated_gzip.nrrd", nrrd("sizes: 64 64 64\nencoding: gzip\n", gzip.compress(b"\1" * 4 * 64 ** 3, mtime=0)[:200]))
    put("nrrd_nan_voxel.nrrd", nrrd("sizes: 2 1 1\nencoding: raw\n", struct.pack("<2f", 1.0, float("nan"))))
    put("nrrd_byte_skip_huge.nrrd", nrrd("sizes: 2 2 2\nencoding: raw\nbyte skip: 9000000000000000000\n", b"\0" * 32))
    put("nrrd_garbage.nrrd", b"NRRD0004\n\xff\xfe\x00garbage: \x01\x02\n\n")
    # NIfTI
    put("nifti_vox_offset.nii", nifti(vox_offset=1e20))
    put("nifti_claims.nii", nifti(dim=(3, 1000, 1000, 1000), datatype=16, bitpix=32, data=b"\0" * 16384))
    put("nifti_claims.nii.gz", gzip.compress(nifti(dim=(3, 1000, 1000, 1000), datatype=16, bitpix=32,
                                                   data=b"\0" * 16384), mtime=0))
    put("nifti_pixdim_nan.nii", nifti(pixdim=(1, float("nan"), 1)))
    put("nifti_pixdim_zero.nii", nifti(pixdim=(0, 1, 1)))
    put("nifti_short.nii", nifti()[:200])
    # raw
    put("raw_8bytes.raw", b"\0" * 8)
    # meshes
    tet = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
    put("mesh_nan_vertex.off", "OFF\n4 4 0\n" + tet.replace("0 1 0", "0 nan 0") + faces)
    put("mesh_inf_vertex.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
        + tet.replace("0 0 1", "0 0 inf") + faces)
    verts = [(0, 0, 0), (1, 0, 0), (0, float("nan"), 0), (0, 0, 1)]
    put("mesh_nan_vertex_binary.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
        b"property float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
        + b"".join(struct.pack("<3f", *v) for v in verts)
        + b"".join(struct.pack("<B3i", 3, *f) for f in [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]))
    put("mesh_bad_index.off", "OFF\n4 4 0\n" + tet + faces.replace("3 1 2 3", "3 1 2 77"))
    put("mesh_huge_count.off", "OFF\n2000000000 2000000000 0\n0 0 0\n")
    put("mesh_huge_count.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1500000000\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1500000000\nproperty list uchar int vertex_indices\n"
        "end_header\n" + "\0" * 64)
    put("mesh_truncated.off", "OFF\n4 4 0\n" + tet[:10])
    # A tetrahedron 2e30 units tall: more than 2^53 slice spacings.
    put("mesh_tall.off", "OFF\n4 4 0\n0 0 -1e30\n1 0 -1e30\n0 1 -1e30\n0 0 1e30\n" + faces)
    # contours and RT Structure Sets
    put("contours_garbage.contours", b"\x00\x01\x02 not a contour file\nslice nan\n")
    put("rtstruct_garbage.dcm", b"\0" * 128 + b"DICM" + b"\xff" * 64)
    # OpenVDB: not a VDB at all, and a header-only stub
    put("vdb_garbage.vdb", b"\x20\x42\x44\x56\0\0\0\0" + b"\xff" * 56)


if __name__ == "__main__":
    main()
