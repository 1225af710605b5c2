#!/usr/bin/env python3
"""What a team's DDS traffic is made of: RTPS datagrams in a pcap, by kind.

    tcpdump -i lo -s 200 -w team.pcap 'udp portrange 18400-18649'   # domain 44: 7400 + 250 * 44 ...
    bench/rtps_census.py team.pcap [--bins SECONDS]

Each datagram is named by its first DATA submessage (else its first
HEARTBEAT, ACKNACK or GAP) and the writer it concerns: spdp (participant
announcements), sedp_pub and sedp_sub (endpoint discovery), wlp (writer
liveliness), or user (the LOST topics, by entity id), and "mc" when sent to a
multicast group. Prints datagrams per second of each kind over the capture,
or, with --bins, a table of them per time bin (how discovery traffic dies
away once a team has found itself). Reads classic pcap from tcpdump
(Ethernet or Linux cooked link types); a snap length of 120 bytes is enough.
"""
import argparse
import collections
import struct
import sys

BUILTIN = {0x000100C2: "spdp", 0x000003C2: "sedp_pub", 0x000004C2: "sedp_sub", 0x000200C2: "wlp"}
KINDS = {0x15: "DATA", 0x16: "DATA_FRAG", 0x07: "HEARTBEAT", 0x06: "ACKNACK", 0x08: "GAP"}
LINK_HEADER = {1: 14, 113: 16}   # Ethernet (lo too), Linux cooked


def writer_name(entity):
    return BUILTIN.get(entity, f"user{entity:08x}")


def classify(rtps):
    """The datagram's kind, e.g. 'DATA spdp' or 'ACKNACK sedp_pub'; None when not RTPS."""
    if rtps[:4] != b"RTPS":
        return None
    pos, first = 20, None
    while pos + 4 <= len(rtps):
        sub, flags = rtps[pos], rtps[pos + 1]
        length = struct.unpack("<H" if flags & 1 else ">H", rtps[pos + 2:pos + 4])[0]
        body = rtps[pos + 4:pos + 4 + length]
        if sub in (0x15, 0x16) and len(body) >= 12:   # extra flags, octets to QoS, reader id, writer id
            return f"{KINDS[sub]} {writer_name(struct.unpack('>I', body[8:12])[0])}"
        if sub in (0x06, 0x07, 0x08) and len(body) >= 8 and first is None:   # reader id, writer id
            first = f"{KINDS[sub]} {writer_name(struct.unpack('>I', body[4:8])[0])}"
        if length == 0:   # the last submessage runs to the end
            break
        pos += 4 + length
    return first or "other"


def datagrams(path):
    """(time s, kind) of each RTPS datagram over UDP/IPv4 in a classic pcap."""
    with open(path, "rb") as f:
        header = f.read(24)
        if len(header) < 24 or header[:4] not in (b"\xd4\xc3\xb2\xa1", b"\x4d\x3c\xb2\xa1"):
            sys.exit(f"rtps_census: {path}: not a classic little-endian pcap (tcpdump -w writes one)")
        nano = header[:4] == b"\x4d\x3c\xb2\xa1"
        link = struct.unpack("<I", header[20:24])[0]
        if link not in LINK_HEADER:
            sys.exit(f"rtps_census: {path}: link type {link} is not Ethernet or Linux cooked")
        while True:
            record = f.read(16)
            if len(record) < 16:
                return
            sec, frac, caplen, _ = struct.unpack("<IIII", record)
            packet = f.read(caplen)
            ip = packet[LINK_HEADER[link]:]
            if len(ip) < 28 or ip[0] >> 4 != 4 or ip[9] != 17:   # IPv4, UDP
                continue
            kind = classify(ip[(ip[0] & 15) * 4 + 8:])
            if kind:
                yield sec + frac / (1e9 if nano else 1e6), ("mc " if ip[16] >= 224 else "") + kind


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("pcap")
    p.add_argument("--bins", type=float, help="a row per bin of this many seconds")
    args = p.parse_args()
    if args.bins is not None and args.bins <= 0:
        sys.exit("rtps_census: --bins: a number of seconds above 0")
    total, bins, first, last = collections.Counter(), collections.defaultdict(collections.Counter), None, None
    for t, kind in datagrams(args.pcap):
        first = t if first is None else first
        last = t
        total[kind] += 1
        if args.bins:
            bins[int((t - first) // args.bins)][kind] += 1
    if not total:
        sys.exit(f"rtps_census: {args.pcap}: no RTPS datagram")
    span = max(last - first, 1e-9)
    print(f"{sum(total.values())} RTPS datagrams in {span:.1f} s: {sum(total.values()) / span:.0f} a second")
    if not args.bins:
        print("| kind | a second | share |\n|---|---:|---:|")
        for kind, n in total.most_common():
            print(f"| {kind} | {n / span:.1f} | {100.0 * n / sum(total.values()):.1f}% |")
        return
    kinds = [k for k, _ in total.most_common()]
    print("| from s | " + " | ".join(kinds) + " | all |\n|---:|" + "---:|" * (len(kinds) + 1))
    for b in sorted(bins):
        row = bins[b]
        print(f"| {b * args.bins:g} | " + " | ".join(f"{row[k] / args.bins:.0f}" for k in kinds) +
              f" | {sum(row.values()) / args.bins:.0f} |")


if __name__ == "__main__":
    main()
