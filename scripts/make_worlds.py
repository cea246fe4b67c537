#!/usr/bin/env python3
"""Generates the simulator worlds in maps/: testroom, office (the default) and large, and two
dialect variants of the office that share its map: office-udk (the sensors USARSim for UDK
gives a robot: no RFID reader, no victim sensor) and office-ut2004 (USARSim 3.x with the
2007+ rules: victims as VictSensor body parts, RFIDTag without Time).

Each world is a ROS map_server map (binary PGM, 0.05 m per pixel; 254 free, 0 occupied,
205 unknown) plus a world.yaml with start poses Start1..Start8, RFID tags and victims, all in
the REP-103 world frame (x right, y up; origin = world pose of the lower-left pixel).
Plain python3 (no numpy); deterministic: the same script writes the same bytes.

  scripts/make_worlds.py [--out maps] [--png DIR]   (--png also writes previews)
"""

import argparse
import math
import os
import random
import struct
import zlib
from collections import deque

RES = 0.05
FREE, WALL, UNKNOWN = 254, 0, 205
ROBOT_RADIUS = 0.3


class Raster:
    """A map image in world coordinates; row 0 is the top (map_server)."""

    def __init__(self, width_m, height_m, fill=UNKNOWN):
        self.w = int(round(width_m / RES))
        self.h = int(round(height_m / RES))
        self.px = bytearray([fill]) * (self.w * self.h)

    def cols(self, x0, x1):
        return max(0, int(round(x0 / RES))), min(self.w, int(round(x1 / RES)))

    def rows(self, y0, y1):  # world y up -> image rows down
        return max(0, self.h - int(round(y1 / RES))), min(self.h, self.h - int(round(y0 / RES)))

    def rect(self, x0, y0, x1, y1, v):
        c0, c1 = self.cols(min(x0, x1), max(x0, x1))
        r0, r1 = self.rows(min(y0, y1), max(y0, y1))
        if c1 <= c0:
            return
        line = bytes([v]) * (c1 - c0)
        for r in range(r0, r1):
            self.px[r * self.w + c0:r * self.w + c1] = line

    def disc(self, cx, cy, radius, v):
        for r in range(*self.rows(cy - radius, cy + radius)):
            y = (self.h - r - 0.5) * RES
            for c in range(*self.cols(cx - radius, cx + radius)):
                x = (c + 0.5) * RES
                if (x - cx) ** 2 + (y - cy) ** 2 <= radius * radius:
                    self.px[r * self.w + c] = v

    def box(self, cx, cy, length, width, yaw, v=WALL):
        """A rotated rectangle (furniture, rubble, a fallen shelf)."""
        ca, sa = math.cos(yaw), math.sin(yaw)
        ext = 0.5 * (abs(length * ca) + abs(width * sa)), 0.5 * (abs(length * sa) + abs(width * ca))
        for r in range(*self.rows(cy - ext[1], cy + ext[1])):
            y = (self.h - r - 0.5) * RES - cy
            for c in range(*self.cols(cx - ext[0], cx + ext[0])):
                x = (c + 0.5) * RES - cx
                u, w = ca * x + sa * y, -sa * x + ca * y
                if abs(u) <= length / 2 and abs(w) <= width / 2:
                    self.px[r * self.w + c] = v

    def free_at(self, x, y):
        c, r = int(x / RES), self.h - 1 - int(y / RES)
        return 0 <= c < self.w and 0 <= r < self.h and self.px[r * self.w + c] == FREE

    def write_pgm(self, path):
        with open(path, "wb") as f:
            f.write(b"P5\n%d %d\n255\n" % (self.w, self.h))
            f.write(bytes(self.px))

    def write_png(self, path, marks=()):
        """Preview: grey map, red start poses, blue tags, green victims."""
        rgb = bytearray()
        for v in self.px:
            rgb += bytes((v, v, v))
        for x, y, colour in marks:
            for dr in range(-3, 4):
                for dc in range(-3, 4):
                    c, r = int(x / RES) + dc, self.h - 1 - int(y / RES) + dr
                    if 0 <= c < self.w and 0 <= r < self.h:
                        rgb[3 * (r * self.w + c):3 * (r * self.w + c) + 3] = bytes(colour)
        raw = b"".join(b"\0" + bytes(rgb[3 * r * self.w:3 * (r + 1) * self.w]) for r in range(self.h))

        def chunk(kind, data):
            body = kind + data
            return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

        with open(path, "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n")
            f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", self.w, self.h, 8, 2, 0, 0, 0)))
            f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
            f.write(chunk(b"IEND", b""))


def clearance(m):
    """Chamfer (3-4) distance in metres from every pixel to the nearest non-free pixel."""
    inf = 1 << 30
    w, h = m.w, m.h
    d = [0 if v != FREE else inf for v in m.px]
    for r in range(h):
        base = r * w
        for c in range(w):
            i = base + c
            v = d[i]
            if v == 0:
                continue
            if c > 0 and d[i - 1] + 3 < v:
                v = d[i - 1] + 3
            if r > 0:
                j = i - w
                if d[j] + 3 < v:
                    v = d[j] + 3
                if c > 0 and d[j - 1] + 4 < v:
                    v = d[j - 1] + 4
                if c < w - 1 and d[j + 1] + 4 < v:
                    v = d[j + 1] + 4
            d[i] = v
    for r in range(h - 1, -1, -1):
        base = r * w
        for c in range(w - 1, -1, -1):
            i = base + c
            v = d[i]
            if v == 0:
                continue
            if c < w - 1 and d[i + 1] + 3 < v:
                v = d[i + 1] + 3
            if r < h - 1:
                j = i + w
                if d[j] + 3 < v:
                    v = d[j] + 3
                if c < w - 1 and d[j + 1] + 4 < v:
                    v = d[j + 1] + 4
                if c > 0 and d[j - 1] + 4 < v:
                    v = d[j - 1] + 4
            d[i] = v
    return [v * RES / 3.0 for v in d]


def reachable(m, dist, start, radius):
    """Pixels a robot disc of `radius` can reach from the world point `start`."""
    w = m.w
    s = (m.h - 1 - int(start[1] / RES)) * w + int(start[0] / RES)
    seen = bytearray(w * m.h)
    seen[s] = 1
    q = deque([s])
    while q:
        i = q.popleft()
        for j in (i - 1, i + 1, i - w, i + w):
            if 0 <= j < len(seen) and not seen[j] and dist[j] > radius:
                seen[j] = 1
                q.append(j)
    return seen


# --- buildings ------------------------------------------------------------------------------

class Building:
    """Rooms off a grid of corridors, inside an exterior wall."""

    def __init__(self, m, rng, x0, y0, x1, y1, outer=0.3, inner=0.2):
        self.m, self.rng = m, rng
        self.x0, self.y0, self.x1, self.y1 = x0, y0, x1, y1
        self.outer, self.inner = outer, inner
        self.rooms = []  # (x0, y0, x1, y1) interiors
        m.rect(x0, y0, x1, y1, WALL)
        m.rect(x0 + outer, y0 + outer, x1 - outer, y1 - outer, FREE)

    def wall(self, x0, y0, x1, y1):
        t = self.inner / 2
        if abs(y1 - y0) < 1e-9:
            self.m.rect(min(x0, x1), y0 - t, max(x0, x1), y0 + t, WALL)
        else:
            self.m.rect(x0 - t, min(y0, y1), x0 + t, max(y0, y1), WALL)

    def door(self, x0, y0, x1, y1, width=None):
        """Opens a door somewhere along the wall segment (x0, y0)-(x1, y1)."""
        width = width or self.rng.uniform(1.0, 1.3)
        t = self.inner / 2 + 0.02
        if abs(y1 - y0) < 1e-9:
            lo, hi = min(x0, x1) + 0.4, max(x0, x1) - 0.4 - width
            if hi < lo:
                return None
            a = self.rng.uniform(lo, hi)
            self.m.rect(a, y0 - t, a + width, y0 + t, FREE)
            return (a + width / 2, y0)
        lo, hi = min(y0, y1) + 0.4, max(y0, y1) - 0.4 - width
        if hi < lo:
            return None
        a = self.rng.uniform(lo, hi)
        self.m.rect(x0 - t, a, x0 + t, a + width, FREE)
        return (x0, a + width / 2)

    def block_of_rooms(self, bx0, by0, bx1, by1, sides, min_w=3.5, max_w=6.0, two_rows=None):
        """Fills a block with rooms. `sides` names the block edges that face a corridor
        ('S', 'N', 'W', 'E'): rooms get doors there; the others get interior doors."""
        horizontal = (bx1 - bx0) >= (by1 - by0)
        for edge, seg in (("S", (bx0, by0, bx1, by0)), ("N", (bx0, by1, bx1, by1)),
                          ("W", (bx0, by0, bx0, by1)), ("E", (bx1, by0, bx1, by1))):
            if edge in sides:
                self.wall(*seg)
        length = (bx1 - bx0) if horizontal else (by1 - by0)
        depth = (by1 - by0) if horizontal else (bx1 - bx0)
        if two_rows is None:
            two_rows = depth > 9.0
        # Cuts along the long axis.
        cuts, pos = [0.0], 0.0
        while length - pos > max_w:
            pos += self.rng.uniform(min_w, max_w)
            if length - pos < min_w:
                break
            cuts.append(pos)
        cuts.append(length)
        rows = [(0.0, depth / 2), (depth / 2, depth)] if two_rows else [(0.0, depth)]
        if two_rows:
            mid = depth / 2
            if horizontal:
                self.wall(bx0, by0 + mid, bx1, by0 + mid)
            else:
                self.wall(bx0 + mid, by0, bx0 + mid, by1)
        for k in range(1, len(cuts) - 1):
            if horizontal:
                self.wall(bx0 + cuts[k], by0, bx0 + cuts[k], by1)
            else:
                self.wall(bx0, by0 + cuts[k], bx1, by0 + cuts[k])
        for ri, (d0, d1) in enumerate(rows):
            for k in range(len(cuts) - 1):
                a0, a1 = cuts[k], cuts[k + 1]
                if horizontal:
                    room = (bx0 + a0, by0 + d0, bx0 + a1, by0 + d1)
                    near = {"S": d0 == 0.0, "N": d1 == depth, "W": k == 0, "E": k == len(cuts) - 2}
                else:
                    room = (bx0 + d0, by0 + a0, bx0 + d1, by0 + a1)
                    near = {"W": d0 == 0.0, "E": d1 == depth, "S": k == 0, "N": k == len(cuts) - 2}
                self._doors_for(room, [e for e in sides if near[e]], horizontal, k, ri, two_rows)
                self.rooms.append(room)

    def _doors_for(self, room, corridor_edges, horizontal, k, ri, two_rows):
        rx0, ry0, rx1, ry1 = room
        segs = {"S": (rx0, ry0, rx1, ry0), "N": (rx0, ry1, rx1, ry1),
                "W": (rx0, ry0, rx0, ry1), "E": (rx1, ry0, rx1, ry1)}
        if corridor_edges:
            self.door(*segs[self.rng.choice(corridor_edges)])
        elif two_rows:  # an inner room: a door to the room on the corridor side
            self.door(*segs["S" if horizontal and ri == 1 else "W" if not horizontal and ri == 1
                            else "N" if horizontal else "E"])
        else:
            self.door(*segs["W" if horizontal else "S"])
        # Some rooms connect to their neighbour too: loops through rooms.
        if k > 0 and self.rng.random() < 0.35:
            self.door(*segs["W" if horizontal else "S"], width=0.9)

    def furnish(self, room, items):
        """Desks, cabinets and chairs, kept off the walls' doorways."""
        rx0, ry0, rx1, ry1 = room
        for _ in range(items):
            kind = self.rng.random()
            if kind < 0.4:  # desk in the middle area
                length, width = self.rng.uniform(1.2, 1.8), self.rng.uniform(0.6, 0.8)
                margin = 1.0
            elif kind < 0.75:  # cabinet against a wall
                length, width = self.rng.uniform(0.8, 1.6), 0.45
                margin = 0.0
            else:  # chair / bin
                length = width = self.rng.uniform(0.35, 0.5)
                margin = 0.8
            yaw = self.rng.choice([0.0, math.pi / 2]) + self.rng.uniform(-0.15, 0.15)
            if margin == 0.0:  # cabinets: flush to a random wall, away from corners
                side = self.rng.choice("SNWE")
                if side in "SN":
                    cx = self.rng.uniform(rx0 + 1.4, rx1 - 1.4) if rx1 - rx0 > 2.9 else None
                    cy = ry0 + 0.35 if side == "S" else ry1 - 0.35
                    yaw = 0.0
                else:
                    cy = self.rng.uniform(ry0 + 1.4, ry1 - 1.4) if ry1 - ry0 > 2.9 else None
                    cx = rx0 + 0.35 if side == "W" else rx1 - 0.35
                    yaw = math.pi / 2
                if cx is None or cy is None:
                    continue
            else:
                if rx1 - rx0 < 2 * margin + 0.5 or ry1 - ry0 < 2 * margin + 0.5:
                    continue
                cx = self.rng.uniform(rx0 + margin + 0.3, rx1 - margin - 0.3)
                cy = self.rng.uniform(ry0 + margin + 0.3, ry1 - margin - 0.3)
            self.m.box(cx, cy, length, width, yaw)

    def rubble(self, cx, cy, spread, pieces, lane=None):
        """Scattered debris around (cx, cy). In a corridor, `lane` = (band_lo, band_hi,
        vertical) keeps a 1 m passage free along the band's high side, so the debris narrows
        the corridor (robots must slow down and steer past it) without closing it."""
        for _ in range(pieces):
            x = cx + self.rng.uniform(-spread, spread)
            y = cy + self.rng.uniform(-spread, spread)
            if self.rng.random() < 0.5:
                self.m.disc(x, y, self.rng.uniform(0.08, 0.22), WALL)
            else:
                self.m.box(x, y, self.rng.uniform(0.2, 0.7), self.rng.uniform(0.1, 0.3),
                           self.rng.uniform(0, math.pi))
        if lane is not None:
            lo, hi, vertical = lane
            reach = spread + 0.6
            if vertical:
                self.m.rect(hi - 1.0, cy - reach, hi, cy + reach, FREE)
            else:
                self.m.rect(cx - reach, hi - 1.0, cx + reach, hi, FREE)


# --- placing robots, tags and victims --------------------------------------------------------

def pick_spots(m, dist, reach, rng, n, min_clear, min_sep, regions, taken=()):
    """n reachable points with clearance, at least min_sep apart, spread over regions."""
    out, tries = [], 0
    while len(out) < n:
        tries += 1
        if tries > 200000:
            raise RuntimeError("cannot place %d items" % n)
        x0, y0, x1, y1 = regions[(len(out) + tries) % len(regions)]
        x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
        c, r = int(x / RES), m.h - 1 - int(y / RES)
        if not (0 <= c < m.w and 0 <= r < m.h):
            continue
        i = r * m.w + c
        if dist[i] < min_clear or not reach_near(m, reach, c, r):
            continue
        if any((x - a) ** 2 + (y - b) ** 2 < min_sep ** 2 for a, b in list(out) + list(taken)):
            continue
        out.append((round(x, 2), round(y, 2)))
    return out


def reach_near(m, reach, c, r, k=8):
    """A robot can get within k pixels (0.4 m) of this pixel."""
    for dr in range(-k, k + 1, 2):
        for dc in range(-k, k + 1, 2):
            cc, rr = c + dc, r + dr
            if 0 <= cc < m.w and 0 <= rr < m.h and reach[rr * m.w + cc]:
                return True
    return False


def write_world(out_dir, name, level, m, starts, tags, victims, png_dir, image=None, sim=()):
    """image: another world's map to share (no map.pgm written); sim: lines of a sim: section."""
    os.makedirs(out_dir, exist_ok=True)
    if image is None:
        m.write_pgm(os.path.join(out_dir, "map.pgm"))
    lines = [
        "# Generated by scripts/make_worlds.py; do not edit by hand.",
        "name: %s" % level,
        "image: %s" % (image or "map.pgm"),
        "resolution: %.2f" % RES,
        "origin: [0.0, 0.0, 0.0]",
        "negate: 0",
        "occupied_thresh: 0.65",
        "free_thresh: 0.196",
        "mode: trinary",
        "start_poses:",
    ]
    for i, (x, y, yaw) in enumerate(starts):
        lines.append("  - {tag: Start%d, x: %.2f, y: %.2f, yaw: %.4f}" % (i + 1, x, y, yaw))
    lines.append("rfid_tags:")
    for i, (x, y) in enumerate(tags):
        lines.append("  - {id: %d, x: %.2f, y: %.2f}" % (i + 1, x, y))
    lines.append("victims:")
    for i, (x, y, status) in enumerate(victims):
        lines.append("  - {id: %d, name: Victim%d, x: %.2f, y: %.2f, status: %s}"
                     % (i + 1, i + 1, x, y, status))
    if sim:
        lines.append("sim:")
        lines += ["  " + line for line in sim]
    with open(os.path.join(out_dir, "world.yaml"), "w") as f:
        f.write("\n".join(lines) + "\n")
    if png_dir and image is None:
        marks = [(x, y, (220, 0, 0)) for x, y, _ in starts]
        marks += [(x, y, (0, 60, 255)) for x, y in tags]
        marks += [(x, y, (0, 170, 0)) for x, y, _ in victims]
        m.write_png(os.path.join(png_dir, name + ".png"), marks)
    print("%s: %dx%d px, %d starts, %d tags, %d victims"
          % (name, m.w, m.h, len(starts), len(tags), len(victims)))


def populate(m, rng, starts, rooms, corridors, n_tags, n_victims, tag_sep=2.0, victim_sep=3.0):
    dist = clearance(m)
    for x, y, _ in starts:
        i = (m.h - 1 - int(y / RES)) * m.w + int(x / RES)
        assert dist[i] > ROBOT_RADIUS + 0.15, ("start pose without clearance", x, y)
    for a in range(len(starts)):
        for b in range(a):
            assert math.hypot(starts[a][0] - starts[b][0], starts[a][1] - starts[b][1]) > 0.9
    reach = reachable(m, dist, starts[0][:2], ROBOT_RADIUS + 0.02)
    for x, y, _ in starts:
        assert reach[(m.h - 1 - int(y / RES)) * m.w + int(x / RES)], ("start cut off", x, y)
    tags = pick_spots(m, dist, reach, rng, n_tags, 0.25, tag_sep, corridors + rooms)
    spots = pick_spots(m, dist, reach, rng, n_victims, 0.3, victim_sep, rooms, taken=tags)
    victims = [(x, y, "alive" if rng.random() < 0.7 else "dead") for x, y in spots]
    return tags, victims


# --- the worlds ------------------------------------------------------------------------------

def make_testroom(rng):
    m = Raster(10.0, 8.0, FREE)
    m.rect(0, 0, 10, 8, WALL)
    m.rect(0.2, 0.2, 9.8, 7.8, FREE)
    m.box(6.5, 5.5, 1.2, 0.8, 0.0)            # a table
    m.disc(3.5, 5.0, 0.2, WALL)               # a pillar
    m.rect(7.6, 1.4, 7.8, 3.6, WALL)          # an L-shaped partition
    m.rect(7.6, 3.4, 8.8, 3.6, WALL)
    m.box(2.0, 7.4, 1.4, 0.5, 0.0)            # a cabinet against the top wall
    starts = [(1.0 + 1.0 * (i % 4), 1.0 + 1.2 * (i // 4), 0.0) for i in range(8)]
    room = [(0.5, 0.5, 9.5, 7.5)]
    tags, victims = populate(m, rng, starts, room, room, 15, 8, 1.2, 1.0)
    return m, starts, tags, victims


def make_office(rng):
    """A 40 x 30 m office floor: a ring of corridors with a cross corridor, rooms on both
    sides, a lobby with pillars, clutter and rubble."""
    m = Raster(41.0, 31.0, UNKNOWN)
    b = Building(m, rng, 0.5, 0.5, 40.5, 30.5)
    # Corridors (free bands): south y 6.5-8.5, north y 22-24, west x 8-10, east x 31-33,
    # middle x 20-22 (a cross corridor between north and south).
    hs = [(6.5, 8.5), (22.0, 24.0)]
    vs = [(8.0, 10.0), (31.0, 33.0)]
    inner = (0.8, 0.8, 40.2, 30.2)
    # Blocks between corridors.
    b.block_of_rooms(inner[0], inner[1], 8.0, 6.5, "NE")
    b.block_of_rooms(10.0, inner[1], 31.0, 6.5, "N")
    b.block_of_rooms(33.0, inner[1], inner[2], 6.5, "NW")
    b.block_of_rooms(inner[0], 8.5, 8.0, 22.0, "E")
    b.block_of_rooms(33.0, 8.5, inner[2], 22.0, "W")
    b.block_of_rooms(inner[0], 24.0, 8.0, inner[3], "SE")
    b.block_of_rooms(10.0, 24.0, 31.0, inner[3], "S")
    b.block_of_rooms(33.0, 24.0, inner[2], inner[3], "SW")
    # The centre between the corridors: west offices, the cross corridor, an open lobby east.
    b.block_of_rooms(10.0, 8.5, 20.0, 22.0, "SNWE", two_rows=True)
    for seg in ((22.0, 8.5, 31.0, 8.5), (22.0, 22.0, 31.0, 22.0), (22.0, 8.5, 22.0, 22.0),
                (31.0, 8.5, 31.0, 22.0)):
        b.wall(*seg)
    b.door(22.0, 8.5, 31.0, 8.5, 2.0)
    b.door(22.0, 22.0, 31.0, 22.0, 2.0)
    b.door(22.0, 8.5, 22.0, 22.0, 1.6)
    b.door(31.0, 8.5, 31.0, 22.0, 1.6)
    for px in (24.5, 28.5):                  # lobby pillars
        for py in (11.5, 15.25, 19.0):
            m.rect(px - 0.2, py - 0.2, px + 0.2, py + 0.2, WALL)
    m.box(26.5, 15.25, 2.4, 0.8, 0.0)        # reception desk
    m.rect(12.0, 26.0, 14.5, 29.9, UNKNOWN)  # stairwell: no data
    m.rect(11.8, 25.8, 14.7, 26.0, WALL)
    # Furniture and rubble.
    rooms = list(b.rooms)
    for room in rooms:
        b.furnish(room, rng.randint(2, 5))
    for cx, cy, lane in ((15.0, 7.5, (6.5, 8.5, False)), (32.0, 15.0, (31.0, 33.0, True)),
                         (21.0, 23.0, (22.0, 24.0, False)), (9.0, 18.0, (8.0, 10.0, True)),
                         (26.0, 12.0, None)):                     # the last one in the lobby
        b.rubble(cx, cy, 0.6, 6, lane)
    m.box(32.45, 11.0, 1.6, 0.45, 1.35)       # a fallen cabinet in the east corridor
    corridors = [(1.0, 6.8, 40.0, 8.2), (1.0, 22.3, 40.0, 23.7), (8.3, 1.0, 9.7, 30.0),
                 (31.3, 1.0, 32.7, 30.0), (20.3, 8.5, 21.7, 22.0), (22.5, 9.0, 30.5, 21.5)]
    starts = [(1.5 + 1.0 * i, 7.5, 0.0) for i in range(8)]
    tags, victims = populate(m, rng, starts, rooms, corridors, 20, 10)
    return m, starts, tags, victims


def make_large(rng):
    """An 80 x 60 m floor: two office wings around a warehouse hall, corridors in a grid."""
    m = Raster(81.0, 61.0, UNKNOWN)
    b = Building(m, rng, 0.5, 0.5, 80.5, 60.5)
    # Horizontal corridors y 14-16.5, 43.5-46; vertical x 14-16.5, 40-42.5, 64-66.5.
    H = [(14.0, 16.5), (43.5, 46.0)]
    V = [(14.0, 16.5), (40.0, 42.5), (64.0, 66.5)]
    xs = [0.8] + [v for band in V for v in band] + [80.2]
    ys = [0.8] + [v for band in H for v in band] + [60.2]
    rooms_regions = []
    for i in range(0, len(xs), 2):
        for j in range(0, len(ys), 2):
            bx0, bx1, by0, by1 = xs[i], xs[i + 1], ys[j], ys[j + 1]
            sides = ("W" if i > 0 else "") + ("E" if i < len(xs) - 2 else "") + \
                    ("S" if j > 0 else "") + ("N" if j < len(ys) - 2 else "")
            if (i, j) == (2, 2):  # the warehouse: an open hall with shelving rows
                for seg in ((bx0, by0, bx1, by0), (bx0, by1, bx1, by1), (bx0, by0, bx0, by1),
                            (bx1, by0, bx1, by1)):
                    b.wall(*seg)
                    b.door(*seg, 2.5)
                for k in range(5):
                    sx = bx0 + 3.5 + 4.0 * k
                    m.rect(sx, by0 + 4.0, sx + 1.0, by0 + 12.0, WALL)
                    m.rect(sx, by0 + 15.0, sx + 1.0, by1 - 4.0, WALL)
                rooms_regions.append((bx0 + 1, by0 + 1, bx1 - 1, by1 - 1))
                continue
            before = len(b.rooms)
            b.block_of_rooms(bx0, by0, bx1, by1, sides)
            rooms_regions += b.rooms[before:]
    for room in list(b.rooms):
        b.furnish(room, rng.randint(2, 5))
    for _ in range(14):
        x, y = rng.uniform(8, 75), rng.choice([15.25, 44.75])
        b.rubble(x, y, 0.7, 6, (y - 0.95, y + 0.95, False))
    for _ in range(8):
        x, y = rng.choice([15.25, 41.25, 65.25]), rng.uniform(5, 55)
        b.rubble(x, y, 0.7, 6, (x - 0.95, x + 0.95, True))
    corridors = [(1, 14.3, 80, 16.2), (1, 43.8, 80, 45.7), (14.3, 1, 16.2, 60),
                 (40.3, 1, 42.2, 60), (64.3, 1, 66.2, 60)]
    # 32 start poses for the scale runs: two rows along the south corridor from its west end,
    # skipping spots the debris leaves too little room at.
    def roomy(x, y, clearance=ROBOT_RADIUS + 0.3):
        return all(m.free_at(x + r * math.cos(a * math.pi / 8), y + r * math.sin(a * math.pi / 8))
                   for a in range(16) for r in (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, clearance))
    starts = []
    x = 2.0
    while len(starts) < 32:
        for y in (14.78, 15.72):
            if roomy(x, y) and len(starts) < 32:
                starts.append((round(x, 2), y, 0.0))
        x += 1.0
    tags, victims = populate(m, rng, starts, rooms_regions, corridors, 30, 16)
    return m, starts, tags, victims


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--out", default=os.path.join(here, "..", "maps"))
    ap.add_argument("--png", default="", help="also write PNG previews into this folder")
    ap.add_argument("--only", default="", help="comma-separated subset of worlds")
    args = ap.parse_args()
    if args.png:
        os.makedirs(args.png, exist_ok=True)
    worlds = [("testroom", "TestRoom", make_testroom, 1), ("office", "Office", make_office, 2),
              ("large", "LargeFloor", make_large, 3)]
    # The office as each real server's robot would see it (src/usarsim/PROTOCOL-NOTES.md).
    variants = {"office": [
        ("office-udk", "Office", ["dialect: udk", "rfid: {enabled: false}",
                                  "victim: {enabled: false}"]),
        ("office-ut2004", "Office", ["dialect: ut2004", "victim: {enabled: false}",
                                     "victim_parts: {enabled: true}"])]}
    for name, level, make, seed in worlds:
        wanted = [v for v in variants.get(name, []) if not args.only or v[0] in args.only.split(",")]
        if args.only and name not in args.only.split(",") and not wanted:
            continue
        m, starts, tags, victims = make(random.Random(seed))
        if not args.only or name in args.only.split(","):
            write_world(os.path.join(args.out, name), name, level, m, starts, tags, victims,
                        args.png)
        for vname, vlevel, sim in wanted:
            write_world(os.path.join(args.out, vname), vname, vlevel, m, starts, tags, victims,
                        args.png, image="../%s/map.pgm" % name, sim=sim)


if __name__ == "__main__":
    main()
