#!/usr/bin/python3
"""Writes ROS 1 bags with Debian's python3-rosbag (the independent writer,
formats.md) for tests/rosbag and the bag fuzz corpus, and for each bag a JSON
file of what was written, message by message, for the C++ tests to compare.

  make_test_bags.py OUT_DIR           test bags + OUT_DIR/<name>.json, and
                                      bad_messages.bag (one topic per ill-formed message)
  make_test_bags.py --corpus OUT_DIR  tiny bags, the seed corpus of fuzz_bag_short

Each test bag holds an Ouster-driver-like organized cloud (x y z f32, 4 bytes
of padding, intensity f32 @16, t u32 @20, reflectivity u16 @24, ring u8 @26 or
u16, noise u16, range u32 @32, point_step 48), a plain unorganized x y z cloud
(point_step 12), sensor_msgs/Imu, and a std_msgs/String topic (not importable).
Record times are written slightly out of order, so readers must sort.
"""
import io
import json
import math
import os
import struct
import sys

import genpy
import rosbag
from sensor_msgs.msg import Imu, PointCloud2, PointField
from std_msgs.msg import String


def fnv1a64(data):
    """FNV-1a 64 of bytes: the C++ test computes the same over the CDR data."""
    h = 0xcbf29ce484222325
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return '%016x' % h


def ouster_cloud(seq, rows, cols, ring_u16):
    fields = [('x', 0, 7), ('y', 4, 7), ('z', 8, 7), ('intensity', 16, 7), ('t', 20, 6),
              ('reflectivity', 24, 4), ('ring', 26, 4 if ring_u16 else 2),
              ('noise', 28 if ring_u16 else 27, 4), ('range', 32, 6)]
    msg = PointCloud2()
    msg.height, msg.width = rows, cols
    msg.fields = [PointField(name=n, offset=o, datatype=d, count=1) for n, o, d in fields]
    msg.is_bigendian = False
    msg.point_step = 48
    msg.row_step = 48 * cols
    data = bytearray()
    for r in range(rows):
        for c in range(cols):
            a = 2 * math.pi * c / cols
            rng = 2.0 + 0.01 * r + 0.001 * seq
            point = bytearray(48)
            struct.pack_into('<fff', point, 0, rng * math.cos(a), rng * math.sin(a), 0.05 * r - 0.4)
            struct.pack_into('<f', point, 12, float('nan'))  # padding: garbage must survive too
            struct.pack_into('<fI', point, 16, float(r * c % 97), c * 48828)
            struct.pack_into('<H', point, 24, (r + c) % 255)
            if ring_u16:
                struct.pack_into('<HH', point, 26, r, 7 * c % 311)
            else:
                struct.pack_into('<BH', point, 26, r, 7 * c % 311)
            struct.pack_into('<I', point, 32, int(rng * 1000))
            data += point
    msg.data = bytes(data)
    msg.is_dense = False
    return msg


def plain_cloud(seq, points):
    msg = PointCloud2()
    msg.height, msg.width = 1, points
    msg.fields = [PointField(name=n, offset=4 * i, datatype=7, count=1) for i, n in enumerate('xyz')]
    msg.point_step, msg.row_step = 12, 12 * points
    msg.data = b''.join(struct.pack('<fff', 0.5 * i, -0.25 * i + seq, 1.0) for i in range(points))
    msg.is_dense = True
    return msg


def imu_message(seq):
    msg = Imu()
    msg.orientation.x, msg.orientation.y, msg.orientation.z, msg.orientation.w = 0.1, -0.2, 0.3 * seq, 0.9
    msg.orientation_covariance = [0.01 * (i + 1) for i in range(9)]
    msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z = 0.01 * seq, -1e-9, math.pi
    msg.angular_velocity_covariance = [-1.0] + [0.0] * 8
    msg.linear_acceleration.x, msg.linear_acceleration.y, msg.linear_acceleration.z = 0.1, 0.2, 9.80665 + seq
    msg.linear_acceleration_covariance = [1.0 / (i + 3) for i in range(9)]
    return msg


def expected_of(topic, msg, t):
    h = msg.header
    entry = {'topic': topic, 'time_sec': t.secs, 'time_nsec': t.nsecs, 'seq': h.seq,
             'stamp_sec': h.stamp.secs, 'stamp_nsec': h.stamp.nsecs, 'frame_id': h.frame_id}
    if isinstance(msg, PointCloud2):
        entry.update({'height': msg.height, 'width': msg.width, 'is_bigendian': bool(msg.is_bigendian),
                      'point_step': msg.point_step, 'row_step': msg.row_step, 'is_dense': bool(msg.is_dense),
                      'data_size': len(msg.data), 'data_fnv1a64': fnv1a64(msg.data),
                      'fields': [{'name': f.name, 'offset': f.offset, 'datatype': f.datatype,
                                  'count': f.count} for f in msg.fields],
                      'first_xyz': list(struct.unpack_from('<fff', msg.data, 0)) if msg.data else []})
    else:
        o, w, a = msg.orientation, msg.angular_velocity, msg.linear_acceleration
        entry.update({'orientation': [o.x, o.y, o.z, o.w],
                      'orientation_covariance': list(msg.orientation_covariance),
                      'angular_velocity': [w.x, w.y, w.z],
                      'angular_velocity_covariance': list(msg.angular_velocity_covariance),
                      'linear_acceleration': [a.x, a.y, a.z],
                      'linear_acceleration_covariance': list(msg.linear_acceleration_covariance)})
    return entry


def write_bag(path, compression, rows, cols, ring_u16, plain_points, clouds, imus_per_cloud, chunk_threshold):
    base = 1_600_000_000
    written = []
    bag = rosbag.Bag(path, 'w', compression=compression, chunk_threshold=chunk_threshold)
    for i in range(clouds):
        t_cloud = genpy.Time(base + i // 10, (i % 10) * 100_000_000 + 17)
        cloud = ouster_cloud(i, rows, cols, ring_u16)
        cloud.header.seq, cloud.header.frame_id = i, 'os1_lidar'
        cloud.header.stamp = genpy.Time(t_cloud.secs, max(0, t_cloud.nsecs - 5_000_000))
        bag.write('/os1_cloud_node/points', cloud, t_cloud)
        written.append(expected_of('/os1_cloud_node/points', cloud, t_cloud))
        plain = plain_cloud(i, plain_points)
        plain.header.seq, plain.header.frame_id = i, 'map'
        plain.header.stamp = t_cloud
        t_plain = genpy.Time(t_cloud.secs, t_cloud.nsecs + 1000)
        bag.write('/plain/points', plain, t_plain)
        written.append(expected_of('/plain/points', plain, t_plain))
        # IMU messages 10 ms apart, written pairwise swapped (k = 1, 0, 3, 2, ...):
        # the bag's record times are out of order.
        order = [k ^ 1 if (k ^ 1) < imus_per_cloud else k for k in range(imus_per_cloud)]
        for k in order:
            t = genpy.Time(t_cloud.secs, t_cloud.nsecs + 10_000_000 * (k + 1))
            imu = imu_message(i * imus_per_cloud + k)
            imu.header.seq, imu.header.frame_id = i * imus_per_cloud + k, 'os1_imu'
            imu.header.stamp = genpy.Time(t.secs, t.nsecs - 1)
            bag.write('/os1_cloud_node/imu', imu, t)
            written.append(expected_of('/os1_cloud_node/imu', imu, t))
        if i == 0:
            t_note = genpy.Time(base, 5)
            bag.write('/notes', String(data='not importable'), t_note)
            written.append({'topic': '/notes', 'time_sec': t_note.secs, 'time_nsec': t_note.nsecs})
    bag.close()
    written.sort(key=lambda e: (e['time_sec'], e['time_nsec']))
    bag = rosbag.Bag(path)
    info = bag.get_type_and_topic_info()
    summary = {'chunks': len(bag._chunks), 'messages': bag.get_message_count(),
               'start_sec': bag.get_start_time(), 'end_sec': bag.get_end_time(),
               'compression': bag.get_compression_info().compression,
               'topics': {name: {'type': t.msg_type, 'count': t.message_count}
                          for name, t in info.topics.items()}}
    # Python's own reader returns the same messages (in chunk order: where
    # chunks overlap in time it does not sort across them; ours does).
    read_back = sorted((topic, t.secs, t.nsecs) for topic, _, t in bag.read_messages())
    assert read_back == sorted((e['topic'], e['time_sec'], e['time_nsec']) for e in written), path
    bag.close()
    with open(path[:-4] + '.json', 'w') as out:
        json.dump({'bag': os.path.basename(path), 'summary': summary, 'messages': written}, out)


def serialized(msg):
    buffer = io.BytesIO()
    msg.serialize(buffer)
    return buffer.getvalue()


def write_bad_messages(path):
    """Well-formed bag, ill-formed messages: one topic per problem."""
    t = genpy.Time(1_600_000_000, 0)
    bag = rosbag.Bag(path, 'w')
    short = plain_cloud(0, 4)
    short.row_step = 12 * 5  # data holds 4 points of 12 bytes, row_step claims 5
    bag.write('/bad/row_step', short, t)
    unknown = plain_cloud(0, 4)
    unknown.fields[2].datatype = 9
    bag.write('/bad/datatype', unknown, t)
    outside = plain_cloud(0, 4)
    outside.fields[2].offset = 10  # a float32 at 10 ends at 14 of a 12-byte point
    bag.write('/bad/offset', outside, t)
    bag.write('/bad/truncated_imu', ('sensor_msgs/Imu', serialized(imu_message(0))[:-8], Imu._md5sum, Imu), t, raw=True)
    bag.write('/bad/long_imu', ('sensor_msgs/Imu', serialized(imu_message(0)) + b'\0', Imu._md5sum, Imu), t, raw=True)
    bag.write('/bad/md5', ('sensor_msgs/Imu', serialized(imu_message(0)), '0' * 32, Imu), t, raw=True)
    bag.close()


def main():
    args = sys.argv[1:]
    corpus = args[:1] == ['--corpus']
    out_dir = args[-1] if args else None
    if out_dir is None or len(args) != (2 if corpus else 1):
        sys.exit('usage: make_test_bags.py [--corpus] OUT_DIR')
    os.makedirs(out_dir, exist_ok=True)
    if corpus:
        for compression in ('none', 'bz2', 'lz4'):
            write_bag(os.path.join(out_dir, 'tiny_%s.bag' % compression), compression, 2, 4, compression == 'bz2',
                      3, 2, 2, 300)
            os.remove(os.path.join(out_dir, 'tiny_%s.json' % compression))
        return
    # ring u8 with none, ring u16 with bz2 and lz4; chunk_threshold small enough
    # for several chunks, one cloud larger than a chunk.
    write_bag(os.path.join(out_dir, 'ouster_none.bag'), 'none', 16, 64, False, 50, 5, 4, 20000)
    write_bag(os.path.join(out_dir, 'ouster_bz2.bag'), 'bz2', 16, 64, True, 50, 5, 4, 20000)
    write_bag(os.path.join(out_dir, 'ouster_lz4.bag'), 'lz4', 16, 64, True, 50, 5, 4, 100000)
    write_bad_messages(os.path.join(out_dir, 'bad_messages.bag'))


if __name__ == '__main__':
    main()
