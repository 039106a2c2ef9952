#!/usr/bin/python3
"""Writes UDP datagrams into a classic pcap file with Python's standard library
only: the independent writer the driver's pcap reader is tested against
(tests/ouster_os1/pcap_test.cc).

  write_pcap.py IN OUT ORDER PRECISION LINK MTU
IN: records of (u16 destination port, u32 length, payload), little-endian.
ORDER: le | be.  PRECISION: us | ns.
LINK: ethernet | sll (Linux cooked v1) | sll2 (v2) | null (BSD loopback) | raw (IP).
MTU: IP packets larger than this are split into IPv4 fragments (0: never).
Timestamps: 1 ms apart from 1700000000 s.
"""
import struct
import sys


def ipv4_packets(payload, port, ident, mtu):
    udp = struct.pack('>HHHH', 40000, port, 8 + len(payload), 0) + payload
    chunk = len(udp) if mtu == 0 else (mtu - 20) // 8 * 8
    packets = []
    for offset in range(0, len(udp), chunk):
        part = udp[offset:offset + chunk]
        more = offset + chunk < len(udp)
        flags = (0x2000 if more else 0) | (offset // 8)
        header = struct.pack('>BBHHHBBH4s4s', 0x45, 0, 20 + len(part), ident, flags, 64, 17, 0,
                             bytes([192, 168, 1, 2]), bytes([192, 168, 1, 100]))
        packets.append(header + part)
    return packets


def link_header(link, e):
    if link == 'ethernet':
        return b'\x00\x11\x22\x33\x44\x55' + b'\x66\x77\x88\x99\xaa\xbb' + b'\x08\x00'
    if link == 'sll':
        # packet type, ARPHRD_ETHER, address length, address (8), protocol
        return struct.pack('>HHH8sH', 0, 1, 6, b'\x66\x77\x88\x99\xaa\xbb\x00\x00', 0x0800)
    if link == 'sll2':
        # protocol, reserved, interface index, ARPHRD_ETHER, packet type, address length, address
        return struct.pack('>HHIHBB8s', 0x0800, 0, 1, 1, 0, 6, b'\x66\x77\x88\x99\xaa\xbb\x00\x00')
    if link == 'null':
        return struct.pack(e + 'I', 2)  # AF_INET in the writer's byte order
    return b''  # raw


LINKTYPES = {'ethernet': 1, 'sll': 113, 'sll2': 276, 'null': 0, 'raw': 101}


def main():
    source, target, order, precision, link, mtu = sys.argv[1:7]
    mtu = int(mtu)
    e = '<' if order == 'le' else '>'
    magic = 0xa1b2c3d4 if precision == 'us' else 0xa1b23c4d
    linktype = LINKTYPES[link]
    data = open(source, 'rb').read()
    out = open(target, 'wb')
    out.write(struct.pack(e + 'IHHiIII', magic, 2, 4, 0, 0, 65535, linktype))
    at, ident, t_ns = 0, 1, 1700000000 * 10**9
    while at < len(data):
        port, length = struct.unpack_from('<HI', data, at)
        payload = data[at + 6:at + 6 + length]
        at += 6 + length
        for packet in ipv4_packets(payload, port, ident, mtu):
            frame = link_header(link, e) + packet
            fraction = (t_ns % 10**9) // (1000 if precision == 'us' else 1)
            out.write(struct.pack(e + 'IIII', t_ns // 10**9, fraction, len(frame), len(frame)))
            out.write(frame)
        ident = (ident + 1) & 0xFFFF
        t_ns += 10**6


if __name__ == '__main__':
    main()
