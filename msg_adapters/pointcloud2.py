"""sensor_msgs/PointCloud2 <-> numpy, for any layout a driver may send.

Camera drivers differ in field datatypes, offsets, padding (point_step > sum of fields, row_step > width*point_step),
byte order and organisation (height > 1). Everything here reads the layout from the message itself through a numpy
structured dtype, so no layout is assumed and no Python loop runs per point.
"""

from __future__ import annotations

import array
from collections.abc import Sequence

import numpy as np
from sensor_msgs.msg import PointCloud2, PointField
from std_msgs.msg import Header

#: PointField datatype constant -> numpy type character.
DATATYPES: dict[int, str] = {
    PointField.INT8: 'i1', PointField.UINT8: 'u1', PointField.INT16: 'i2', PointField.UINT16: 'u2',
    PointField.INT32: 'i4', PointField.UINT32: 'u4', PointField.FLOAT32: 'f4', PointField.FLOAT64: 'f8',
}
_CODES: dict[str, int] = {v: k for k, v in DATATYPES.items()}
#: most points a cloud may hold (a 2048 x 2048 organised cloud): checked before anything is decoded, so a
#: message that claims more (or a 5 M point scan) costs nothing; object clouds need ~10^4
MAX_POINTS = 2048 * 2048


class CloudFormatError(ValueError):
    """The PointCloud2 cannot be decoded (inconsistent sizes, unknown datatype, missing x/y/z)."""


def _order(is_bigendian: bool) -> str:
    return '>' if is_bigendian else '<'


def fields_to_dtype(fields: Sequence[PointField], point_step: int, is_bigendian: bool = False) -> np.dtype:
    """Structured dtype of one point, honouring every field's offset and the point_step padding."""
    names, formats, offsets = [], [], []
    for f in fields:
        if f.count == 0:
            continue  # a zero-count field carries no data
        if f.datatype not in DATATYPES:
            raise CloudFormatError(f'field {f.name!r} has unknown PointField datatype {f.datatype}')
        if f.name in names:
            raise CloudFormatError(f'field {f.name!r} appears twice')
        base = np.dtype(_order(is_bigendian) + DATATYPES[f.datatype])
        fmt = base if f.count == 1 else np.dtype((base, (int(f.count),)))
        if f.offset + fmt.itemsize > point_step:
            raise CloudFormatError(f'field {f.name!r} (offset {f.offset}, {fmt.itemsize} bytes) exceeds '
                                   f'point_step {point_step}')
        names.append(f.name)
        formats.append(fmt)
        offsets.append(int(f.offset))
    try:
        return np.dtype({'names': names, 'formats': formats, 'offsets': offsets, 'itemsize': int(point_step)})
    except ValueError as exc:  # overlapping fields
        raise CloudFormatError(f'fields do not fit the point layout: {exc}') from exc


def dtype_to_fields(dtype: np.dtype) -> list[PointField]:
    """PointFields for a structured dtype (offsets and counts as laid out in `dtype`)."""
    out = []
    for name in dtype.names:
        sub, offset = dtype.fields[name][:2]
        base, count = (sub.base, int(np.prod(sub.shape))) if sub.shape else (sub, 1)
        code = _CODES.get(base.kind + str(base.itemsize))
        if code is None:
            raise CloudFormatError(f'field {name!r}: numpy type {base} has no PointField datatype')
        out.append(PointField(name=name, offset=int(offset), datatype=code, count=count))
    return out


def num_points(msg: PointCloud2) -> int:
    return int(msg.width) * int(msg.height)


def read_points(msg: PointCloud2) -> np.ndarray:
    """All points as a structured array of shape (height, width); row padding is skipped, nothing is copied
    when the rows are dense."""
    h, w = int(msg.height), int(msg.width)
    if h * w > MAX_POINTS:
        raise CloudFormatError(f'cloud has {h * w} points ({w} x {h}); at most {MAX_POINTS} are decoded: '
                               'downsample or crop it at the source')
    dtype = fields_to_dtype(msg.fields, msg.point_step, msg.is_bigendian)
    if h * w == 0:
        return np.zeros((h, w), dtype=dtype)
    row_bytes = w * int(msg.point_step)
    if msg.row_step < row_bytes:
        raise CloudFormatError(f'row_step {msg.row_step} < width*point_step {row_bytes}')
    buf = np.frombuffer(msg.data, dtype=np.uint8)
    need = (h - 1) * int(msg.row_step) + row_bytes
    if buf.size < need:
        raise CloudFormatError(f'data has {buf.size} bytes, layout needs {need}')
    if msg.row_step == row_bytes:
        return buf[:h * row_bytes].view(dtype).reshape(h, w)
    rows = np.lib.stride_tricks.as_strided(buf, shape=(h, row_bytes), strides=(int(msg.row_step), 1))
    return np.ascontiguousarray(rows).view(dtype).reshape(h, w)


def pointcloud2_to_xyz(msg: PointCloud2, skip_nonfinite: bool = True) -> np.ndarray:
    """(N, 3) float64 x, y, z in the cloud's frame, row-major over an organised cloud; points with a NaN or inf
    coordinate are dropped (organised clouds mark missing depth that way). Other fields (rgb, normals) are ignored."""
    names = {f.name for f in msg.fields if f.count > 0}
    missing = [c for c in 'xyz' if c not in names]
    if missing:
        raise CloudFormatError(f'cloud has no field(s) {missing}; fields: {sorted(names)}')
    pts = read_points(msg).reshape(-1)
    xyz = np.empty((pts.shape[0], 3), dtype=np.float64)
    for i, c in enumerate('xyz'):
        col = pts[c]
        if col.ndim != 1:
            raise CloudFormatError(f'field {c!r} has count > 1')
        with np.errstate(invalid='ignore', over='ignore'):  # non-finite values are dropped below, not warned about
            xyz[:, i] = col
    if skip_nonfinite:
        xyz = xyz[np.isfinite(xyz).all(axis=1)]
    return xyz


NORMAL_FIELDS = ('normal_x', 'normal_y', 'normal_z')  # PCL's PointNormal names


def has_normals(msg: PointCloud2) -> bool:
    names = {f.name for f in msg.fields if f.count > 0}
    return all(n in names for n in NORMAL_FIELDS)


def pointcloud2_to_points(msg: PointCloud2) -> np.ndarray:
    """(N, 3) x, y, z, or (N, 6) x, y, z + normal_x, normal_y, normal_z when the cloud carries normals (as PCL's
    PointNormal clouds do), points with a non-finite coordinate dropped; a normal may still be NaN or zero
    (grasp_service.scene_input.split_normals fills those from neighbours)."""
    xyz = pointcloud2_to_xyz(msg, skip_nonfinite=False)
    if has_normals(msg):
        pts = read_points(msg).reshape(-1)
        nrm = np.empty_like(xyz)
        for i, c in enumerate(NORMAL_FIELDS):
            col = pts[c]
            if col.ndim != 1:
                raise CloudFormatError(f'field {c!r} has count > 1')
            nrm[:, i] = col
        xyz = np.hstack([xyz, nrm])
    return xyz[np.isfinite(xyz[:, :3]).all(axis=1)]


def array_to_pointcloud2(points: np.ndarray, header: Header | None = None, frame_id: str = '',
                         is_bigendian: bool = False, row_step: int | None = None,
                         is_dense: bool | None = None) -> PointCloud2:
    """PointCloud2 from a structured array of shape (N,) (unorganised) or (H, W) (organised).

    The array's dtype defines the fields, offsets and point_step (its itemsize); `is_bigendian` selects the byte
    order written; `row_step` may exceed width*point_step to add row padding (zeros)."""
    pts = np.asarray(points)
    if pts.dtype.names is None:
        raise CloudFormatError('array_to_pointcloud2 needs a structured array; use xyz_to_pointcloud2 for (N, 3)')
    if pts.ndim == 1:
        pts = pts.reshape(1, -1)
    if pts.ndim != 2:
        raise CloudFormatError(f'points must be (N,) or (H, W), got shape {pts.shape}')
    h, w = pts.shape
    order = _order(is_bigendian)
    dtype = np.dtype({'names': list(pts.dtype.names),
                      'formats': [_with_order(pts.dtype.fields[n][0], order) for n in pts.dtype.names],
                      'offsets': [pts.dtype.fields[n][1] for n in pts.dtype.names],
                      'itemsize': pts.dtype.itemsize})
    dense = np.ascontiguousarray(pts.astype(dtype, copy=False))
    step = dtype.itemsize
    row_bytes = w * step
    rs = row_bytes if row_step is None else int(row_step)
    if rs < row_bytes:
        raise CloudFormatError(f'row_step {rs} < width*point_step {row_bytes}')
    raw = dense.view(np.uint8).reshape(h, row_bytes)
    if rs > row_bytes:
        raw = np.concatenate([raw, np.zeros((h, rs - row_bytes), dtype=np.uint8)], axis=1)
    if is_dense is None:
        is_dense = _all_finite(dense)
    msg = PointCloud2()
    msg.header = header if header is not None else Header(frame_id=frame_id)
    msg.height, msg.width = int(h), int(w)
    msg.fields = dtype_to_fields(dtype)
    msg.is_bigendian = bool(is_bigendian)
    msg.point_step = int(step)
    msg.row_step = int(rs)
    msg.is_dense = bool(is_dense)
    msg.data = array.array('B', raw.tobytes())
    return msg


def xyz_to_pointcloud2(xyz: np.ndarray, header: Header | None = None, frame_id: str = '',
                       datatype: int = PointField.FLOAT32) -> PointCloud2:
    """Unorganised x, y, z cloud (the common case: what a segmentation node publishes)."""
    xyz = np.asarray(xyz, dtype=np.float64).reshape(-1, 3)
    t = np.dtype(DATATYPES[datatype])
    arr = np.zeros(xyz.shape[0], dtype=[('x', t), ('y', t), ('z', t)])
    for i, c in enumerate('xyz'):
        arr[c] = xyz[:, i]
    return array_to_pointcloud2(arr, header=header, frame_id=frame_id)


def empty_cloud(header: Header | None = None, frame_id: str = '') -> PointCloud2:
    """A cloud that has x, y, z fields but no points (what a segmenter sends when it found nothing)."""
    return xyz_to_pointcloud2(np.zeros((0, 3)), header=header, frame_id=frame_id)


def is_unset(msg: PointCloud2) -> bool:
    """True for a default-constructed cloud (no fields, no points): a request that leaves `cloud` out."""
    return len(msg.fields) == 0 and num_points(msg) == 0 and len(msg.data) == 0


def _with_order(t: np.dtype, order: str) -> np.dtype:
    if t.shape:
        return np.dtype((t.base.newbyteorder(order), t.shape))
    return t.newbyteorder(order) if t.itemsize > 1 else t


def _all_finite(arr: np.ndarray) -> bool:
    for n in arr.dtype.names:
        col = arr[n]
        if col.dtype.kind == 'f' and not np.isfinite(col).all():
            return False
    return True

