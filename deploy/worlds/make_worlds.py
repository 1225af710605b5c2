#!/usr/bin/env python3
"""Generates the world suite: seeded families of buildings, as ROS map_server
maps (YAML + PGM) with a scenario each, so that every rule is measured on many
buildings and not on the office alone.

    python3 deploy/worlds/make_worlds.py --out DIR                 # the suite (suite.txt beside this file)
    python3 deploy/worlds/make_worlds.py --out DIR loop-3 hall-7   # chosen worlds, FAMILY-SEED

Writes DIR/maps/NAME.{yaml,pgm} and DIR/scenarios/NAME.yaml, NAME being
FAMILY-SEED, and prints one line per world (family, seed, route lengths). The
same family and seed give the same bytes on any machine (random.Random).

Families (every length in m; corridors are 1.6 to 2.2 wide, doors 0.9 to 1.1,
and some corridors are pinched by door frames to gaps of 0.8 to 1.0):
  corridors     an office floor: a grid of junctions joined by a random
                spanning tree of corridors plus a few loops, offices behind
                doors; home and source at far-apart junctions
  loop          a ring corridor with a short and a long way between home and
                source, side rooms and dead-end stubs
  warehouse     a hall of shelving blocks: parallel aisles and cross aisles,
                many routes of equal length
  hall          an open hall with pillars, a door to a corridor and the side
                room at its end
  deadend       a winding corridor with long dead-end branches, some ending in
                rooms
  three_places  a corridors floor with three Places, task
                [source1, home, source2, home]
  strangers     a corridors floor whose robots are switched on where they
                stand: each at its own spot and heading, knowing no Event
                (start_event ""), so their frames are unrelated; the team
                runs the pessimistic policy
  real          SLAM maps of real buildings, checked in under real/ with
                their scenarios (real/LICENSES.md), copied as they are:
                real-N is real/scenarios/real-N.yaml

Every world is checked before it is written: each leg of its task is 30 to
120 m long by the shortest path for a robot of radius 0.3 m, or the family
draws again (from the same seeded generator).
"""
import argparse
import heapq
import math
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "maps"))
from make_maps import write_map  # noqa: E402  (the office's map writer)

ROUTE_MIN, ROUTE_MAX = 30.0, 120.0
CELL = 0.2        # m, the grid on which routes are checked
CLEARANCE = 0.3   # m, a robot's radius plus a margin
WALL = 0.3        # m, least wall between two carved spaces
# The paper's robots (III): drifts as Fig. 4 shows them, started 30 s apart.
ROBOTS = [("tanis", 0.35, 0.004), ("bug", -1.0, -0.006), ("fly", 2.0, 0.008), ("ant", 0.8, -0.003)]


class World:
    def __init__(self, family, width, height):
        self.family, self.width, self.height = family, width, height
        self.free, self.blocks, self.places = [], [], []   # rects; rects; (event, x, y)
        self.task = ["source", "home"]
        self.starts = None   # [(x, y, theta)] per robot when they start apart, knowing no Event

    def carve(self, x0, y0, x1, y1):
        self.free.append((min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1)))

    def block(self, x0, y0, x1, y1):
        self.blocks.append((min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1)))


def overlaps(a, b, margin=0.0):
    return a[0] < b[2] + margin and b[0] < a[2] + margin and a[1] < b[3] + margin and b[1] < a[3] + margin


def fits(rect, taken, width, height, margin=WALL):
    if rect[0] < 0.5 or rect[1] < 0.5 or rect[2] > width - 0.5 or rect[3] > height - 0.5:
        return False
    return not any(overlaps(rect, t, margin) for t in taken)


def corridor(w, a, b, width):
    """An axis-aligned corridor from point a to point b (same x or same y)."""
    h = width / 2
    w.carve(min(a[0], b[0]) - h, min(a[1], b[1]) - h, max(a[0], b[0]) + h, max(a[1], b[1]) + h)


def pinch(w, rng, a, b, width):
    """A door frame across the corridor a-b that leaves a gap of 0.8 to 1.0 m."""
    gap = rng.uniform(0.8, 1.0)
    t = rng.uniform(0.35, 0.65)
    x, y = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
    side = (width - gap) / 2
    if a[1] == b[1]:   # east-west: the frame is two posts from the walls
        w.block(x - 0.1, y - width / 2, x + 0.1, y - width / 2 + side)
        w.block(x - 0.1, y + width / 2 - side, x + 0.1, y + width / 2)
    else:
        w.block(x - width / 2, y - 0.1, x - width / 2 + side, y + 0.1)
        w.block(x + width / 2 - side, y - 0.1, x + width / 2, y + 0.1)


def room_off(w, rng, a, b, width, taken):
    """An office beside corridor a-b behind a 0.9-1.1 m door, where it fits."""
    rw, rd = rng.uniform(3.5, 6.0), rng.uniform(3.0, 5.0)
    door = rng.uniform(0.9, 1.1)
    t = rng.uniform(0.3, 0.7)
    x, y = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
    s = rng.choice((-1, 1))
    h = width / 2
    if a[1] == b[1]:
        y0 = y + s * (h + WALL)
        room = (x - rw / 2, min(y0, y0 + s * rd), x + rw / 2, max(y0, y0 + s * rd))
        doorway = (x - door / 2, min(y + s * h, y0), x + door / 2, max(y + s * h, y0))
    else:
        x0 = x + s * (h + WALL)
        room = (min(x0, x0 + s * rd), y - rw / 2, max(x0, x0 + s * rd), y + rw / 2)
        doorway = (min(x + s * h, x0), y - door / 2, max(x + s * h, x0), y + door / 2)
    if not fits(room, taken, w.width, w.height):
        return False
    w.carve(*room)
    w.carve(*doorway)
    taken.append(room)
    return True


# ---- families -------------------------------------------------------------

def corridor_grid(rng, family):
    """A grid of junctions joined by a random spanning tree plus a few loops."""
    nx, ny = rng.randint(3, 5), rng.randint(2, 4)
    px, py = rng.uniform(9.0, 15.0), rng.uniform(8.0, 13.0)
    cw = rng.uniform(1.6, 2.2)
    margin = 3.0
    w = World(family, (nx - 1) * px + 2 * margin, (ny - 1) * py + 2 * margin)
    node = lambda i, j: (margin + i * px, margin + j * py)
    # Randomised depth-first spanning tree, then loops.
    seen, edges, stack = {(0, 0)}, set(), [(0, 0)]
    while stack:
        i, j = stack[-1]
        nbrs = [(i + di, j + dj) for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1))
                if 0 <= i + di < nx and 0 <= j + dj < ny and (i + di, j + dj) not in seen]
        if not nbrs:
            stack.pop()
            continue
        n = rng.choice(nbrs)
        seen.add(n)
        edges.add(tuple(sorted(((i, j), n))))
        stack.append(n)
    for i in range(nx):
        for j in range(ny):
            for n in ((i + 1, j), (i, j + 1)):
                if n[0] < nx and n[1] < ny and rng.random() < 0.15:
                    edges.add(((i, j), n))
    taken = []
    for a, b in sorted(edges):
        corridor(w, node(*a), node(*b), cw)
        pa, pb = node(*a), node(*b)
        h = cw / 2
        taken.append((min(pa[0], pb[0]) - h, min(pa[1], pb[1]) - h, max(pa[0], pb[0]) + h, max(pa[1], pb[1]) + h))
    for a, b in sorted(edges):
        if rng.random() < 0.5:
            room_off(w, rng, node(*a), node(*b), cw, taken)
        if rng.random() < 0.2:
            pinch(w, rng, node(*a), node(*b), cw)
    degree = {}
    for a, b in edges:
        degree[a] = degree.get(a, 0) + 1
        degree[b] = degree.get(b, 0) + 1
    return w, [node(*k) for k in sorted(degree)], [node(*k) for k in sorted(degree) if degree[k] == 1]


def far_pair(rng, w, candidates, leaves):
    """home at a random junction (a dead end where there is one), source at the junction farthest from it."""
    home = rng.choice(leaves or candidates)
    dist, _ = route_field(w, home)
    scored = [(cell_distance(dist, c), c) for c in candidates if c != home]
    scored = [s for s in scored if ROUTE_MIN <= s[0] <= ROUTE_MAX]
    if not scored:
        return None
    return home, max(scored)[1]


def corridors(rng):
    w, nodes, leaves = corridor_grid(rng, "corridors")
    pair = far_pair(rng, w, nodes, leaves)
    if pair is None:
        return None
    w.places = [("home",) + pair[0], ("source",) + pair[1]]
    return w


def three_places(rng):
    w, nodes, leaves = corridor_grid(rng, "three_places")
    home = rng.choice(nodes)
    dist, _ = route_field(w, home)
    far = sorted(((cell_distance(dist, c), c) for c in nodes if c != home), reverse=True)
    far = [f for f in far if ROUTE_MIN <= f[0] <= ROUTE_MAX]
    if len(far) < 2:
        return None
    s1 = far[0][1]
    # The second source lies away from the first: the farthest junction at least 20 m from it.
    d1, _ = route_field(w, s1)
    rest = [f for f in far[1:] if cell_distance(d1, f[1]) >= 20.0]
    if not rest:
        return None
    w.places = [("home",) + home, ("source1",) + s1, ("source2",) + rest[0][1]]
    w.task = ["source1", "home", "source2", "home"]
    return w


def loop(rng):
    cw = rng.uniform(1.6, 2.2)
    lw, lh = rng.uniform(22.0, 40.0), rng.uniform(12.0, 24.0)
    margin = 7.0
    w = World("loop", lw + 2 * margin, lh + 2 * margin)
    corners = [(margin, margin), (margin + lw, margin), (margin + lw, margin + lh), (margin, margin + lh)]
    sides = list(zip(corners, corners[1:] + corners[:1]))
    taken = []
    for a, b in sides:
        corridor(w, a, b, cw)
        h = cw / 2
        taken.append((min(a[0], b[0]) - h, min(a[1], b[1]) - h, max(a[0], b[0]) + h, max(a[1], b[1]) + h))
    perimeter = 2 * (lw + lh)

    def at(s):   # the point s m along the ring from the first corner, anticlockwise
        s %= perimeter
        for a, b in sides:
            length = abs(b[0] - a[0]) + abs(b[1] - a[1])
            if s <= length:
                f = s / length
                return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))
            s -= length
        return corners[0]
    s_home = rng.uniform(0.0, perimeter)
    s_source = s_home + rng.uniform(0.32, 0.44) * perimeter
    # Stubs: dead-end corridors off the outside of the ring.
    for _ in range(rng.randint(1, 3)):
        s = rng.uniform(0.0, perimeter)
        p = at(s)
        length = rng.uniform(4.0, margin - 1.5)
        dx = -1 if p[0] <= margin + 0.01 else 1 if p[0] >= margin + lw - 0.01 else 0
        dy = 0 if dx else (-1 if p[1] <= margin + 0.01 else 1)
        end = (p[0] + dx * length, p[1] + dy * length)
        stub = (min(p[0], end[0]) - cw / 2, min(p[1], end[1]) - cw / 2, max(p[0], end[0]) + cw / 2, max(p[1], end[1]) + cw / 2)
        if 0.5 < stub[0] and 0.5 < stub[1] and stub[2] < w.width - 0.5 and stub[3] < w.height - 0.5:
            corridor(w, p, end, cw)
            taken.append(stub)
    for a, b in sides:
        if rng.random() < 0.6:
            room_off(w, rng, a, b, cw, taken)
        if rng.random() < 0.25:
            pinch(w, rng, a, b, cw)
    w.places = [("home",) + at(s_home), ("source",) + at(s_source)]
    return w


def warehouse(rng):
    hw, hh = rng.uniform(40.0, 70.0), rng.uniform(24.0, 40.0)
    w = World("warehouse", hw + 2.0, hh + 2.0)
    w.carve(1.0, 1.0, 1.0 + hw, 1.0 + hh)
    aisle, depth = rng.uniform(1.6, 2.4), rng.uniform(1.0, 1.6)
    cross = rng.uniform(2.4, 3.2)
    blocks_x = 5
    bay = 6.0   # free floor along the west and east walls, for home and source
    block_w = (hw - 2 * bay - (blocks_x - 1) * cross) / blocks_x
    if block_w < 4.0:
        return None
    y = 1.0 + cross
    while y + depth <= 1.0 + hh - cross:
        for k in range(blocks_x):
            x0 = 1.0 + bay + k * (block_w + cross)
            w.block(x0, y, x0 + block_w, y + depth)
        y += depth + aisle
    home = (1.0 + bay / 2, 1.0 + rng.uniform(0.25, 0.75) * hh)
    source = (1.0 + hw - bay / 2, 1.0 + rng.choice((rng.uniform(0.1, 0.3), rng.uniform(0.7, 0.9))) * hh)
    w.places = [("home",) + home, ("source",) + source]
    return w


def hall(rng):
    hw, hh = rng.uniform(25.0, 40.0), rng.uniform(20.0, 30.0)
    cl = rng.uniform(8.0, 20.0)   # the corridor from the hall's door to the side room
    room_w, room_d = rng.uniform(5.0, 8.0), rng.uniform(4.0, 6.0)
    w = World("hall", hw + cl + room_d + 4.0, hh + 2.0)
    w.carve(1.0, 1.0, 1.0 + hw, 1.0 + hh)
    door_y = 1.0 + rng.uniform(0.25, 0.75) * hh
    door = rng.uniform(1.0, 1.4)
    w.carve(1.0 + hw, door_y - door / 2, 1.0 + hw + WALL, door_y + door / 2)
    cw = rng.uniform(1.6, 2.2)
    x0 = 1.0 + hw + WALL
    w.carve(x0, door_y - cw / 2, x0 + cl, door_y + cw / 2)
    w.carve(x0 + cl, door_y - room_w / 2, x0 + cl + room_d, door_y + room_w / 2)
    home = (2.5, 1.0 + rng.choice((2.0, hh - 2.0)))
    source = (x0 + cl + room_d / 2, door_y)
    pillars = []
    for _ in range(300):
        if len(pillars) >= rng.randint(12, 25):
            break
        s = rng.uniform(0.4, 1.2)
        x, y = rng.uniform(3.0, hw - 2.0), rng.uniform(3.0, hh - 1.0)
        p = (x, y, x + s, y + s)
        if any(overlaps(p, q, 1.6) for q in pillars) or math.hypot(x - home[0], y - home[1]) < 3.0:
            continue
        if x + s > hw - 1.0 and abs(y - door_y) < 3.0:   # keep the door clear
            continue
        pillars.append(p)
        w.block(*p)
    w.places = [("home",) + home, ("source",) + source]
    return w


def deadend(rng):
    cw = rng.uniform(1.6, 2.0)
    # A winding corridor: east, then north or south, then east, ...
    pts = [(24.0, 0.0)]   # room for branches on every side
    turns = rng.randint(2, 4)
    for k in range(turns + 1):
        x, y = pts[-1]
        if k % 2 == 0:
            pts.append((x + rng.uniform(10.0, 25.0), y))
        else:
            pts.append((x, y + rng.choice((-1, 1)) * rng.uniform(8.0, 18.0)))
    ys = [p[1] for p in pts]
    lo = min(ys)
    height = max(ys) - lo + 2 * 24.0
    pts = [(x, y - lo + 24.0) for x, y in pts]
    w = World("deadend", pts[-1][0] + 24.0, height)
    taken = []
    for a, b in zip(pts, pts[1:]):
        corridor(w, a, b, cw)
        taken.append((min(a[0], b[0]) - cw / 2, min(a[1], b[1]) - cw / 2, max(a[0], b[0]) + cw / 2, max(a[1], b[1]) + cw / 2))
    # Long dead-end branches, perpendicular to the corridor, some ending in a room.
    wanted, made = rng.randint(3, 6), 0
    for _ in range(60):
        if made >= wanted:
            break
        a, b = rng.choice(list(zip(pts, pts[1:])))
        t = rng.uniform(0.2, 0.8)
        p = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
        length = rng.uniform(8.0, 20.0)
        d = rng.choice((-1, 1))
        end = (p[0], p[1] + d * length) if a[1] == b[1] else (p[0] + d * length, p[1])
        # The branch's own rect begins a wall's width clear of the corridor it leaves.
        off, far = cw / 2 + WALL, length + cw / 2
        if a[1] == b[1]:
            branch = (p[0] - cw / 2, min(p[1] + d * off, p[1] + d * far), p[0] + cw / 2, max(p[1] + d * off, p[1] + d * far))
        else:
            branch = (min(p[0] + d * off, p[0] + d * far), p[1] - cw / 2, max(p[0] + d * off, p[0] + d * far), p[1] + cw / 2)
        if not fits(branch, taken, w.width, w.height):
            continue
        corridor(w, p, end, cw)
        taken.append(branch)
        made += 1
        if rng.random() < 0.5:
            rs = rng.uniform(3.0, 5.0)
            room = (end[0] - rs / 2, end[1] - rs / 2, end[0] + rs / 2, end[1] + rs / 2)
            if fits(room, [t for t in taken if t is not branch], w.width, w.height):
                w.carve(*room)
                taken.append(room)
    for a, b in zip(pts, pts[1:]):
        if rng.random() < 0.25:
            pinch(w, rng, a, b, cw)
    w.places = [("home", pts[0][0] + 1.0, pts[0][1]), ("source", pts[-1][0] - 1.0, pts[-1][1])]
    return w


def strangers(rng):
    w = corridors(rng)
    if w is not None:
        w.family = "strangers"
    return w


def clear_of_walls(w, p, radius):
    """Whether the disc of `radius` about p is free: points on rings of it lie in free space and in no block."""
    for r in (radius / 2, radius):
        for k in range(24):
            a = 2 * math.pi * k / 24
            q = (p[0] + r * math.cos(a), p[1] + r * math.sin(a))
            inside = lambda b: b[0] <= q[0] <= b[2] and b[1] <= q[1] <= b[3]
            if not any(inside(b) for b in w.free) or any(inside(b) for b in w.blocks):
                return False
    return True


def scatter(rng, w):
    """Spots for the robots to be switched on at: 1 m clear of walls, reachable from home, 4 m apart and from Places."""
    dist, _ = route_field(w, next((x, y) for e, x, y in w.places if e == "home"))
    spots = sorted(dist)
    chosen = []
    taken = [(x, y) for _, x, y in w.places]
    for _ in range(2000):
        if len(chosen) == len(ROBOTS):
            break
        i, j = rng.choice(spots)
        p = ((i + 0.5) * CELL, (j + 0.5) * CELL)
        if all(math.hypot(p[0] - q[0], p[1] - q[1]) >= 4.0 for q in taken) and clear_of_walls(w, p, 1.0):
            taken.append(p)
            chosen.append((p[0], p[1], rng.uniform(-math.pi, math.pi)))
    return chosen if len(chosen) == len(ROBOTS) else None


FAMILIES = {"corridors": corridors, "loop": loop, "warehouse": warehouse, "hall": hall, "deadend": deadend,
            "three_places": three_places, "strangers": strangers, "real": None}


# ---- checking routes --------------------------------------------------------

def grid_of(w):
    """Free cells of CELL m whose centre is at least CLEARANCE from every wall."""
    nx, ny = int(math.ceil(w.width / CELL)), int(math.ceil(w.height / CELL))
    free = [[False] * nx for _ in range(ny)]
    for boxes, value in ((w.free, True), (w.blocks, False)):
        for (x0, y0, x1, y1) in boxes:
            for j in range(max(int(y0 / CELL), 0), min(int(math.ceil(y1 / CELL)), ny)):
                cy = (j + 0.5) * CELL
                if not y0 <= cy <= y1:
                    continue
                row = free[j]
                for i in range(max(int(x0 / CELL), 0), min(int(math.ceil(x1 / CELL)), nx)):
                    if x0 <= (i + 0.5) * CELL <= x1:
                        row[i] = value
    # Clearance: two chamfer passes give each cell its distance (in cells) to a wall.
    inf = 10 ** 6
    d = [[0 if not free[j][i] else inf for i in range(nx)] for j in range(ny)]
    for j in range(ny):
        for i in range(nx):
            if d[j][i]:
                best = d[j][i]
                if i > 0: best = min(best, d[j][i - 1] + 1)
                if j > 0: best = min(best, d[j - 1][i] + 1)
                d[j][i] = best
    for j in range(ny - 1, -1, -1):
        for i in range(nx - 1, -1, -1):
            if d[j][i]:
                best = d[j][i]
                if i < nx - 1: best = min(best, d[j][i + 1] + 1)
                if j < ny - 1: best = min(best, d[j + 1][i] + 1)
                d[j][i] = best
    need = CLEARANCE / CELL
    return [[d[j][i] > need for i in range(nx)] for j in range(ny)]


_grids = {}


def route_field(w, start):
    """Shortest-path distance (m) from start to every cell, 8-connected, and the parent of each cell."""
    # One grid at a time, held with its world (an id alone could be a dead world's, reused).
    if _grids.get("world") is not w:
        _grids["world"], _grids["grid"] = w, grid_of(w)
    ok = _grids["grid"]
    ny, nx = len(ok), len(ok[0])
    si, sj = int(start[0] / CELL), int(start[1] / CELL)
    dist, parent = {}, {}
    if not (0 <= si < nx and 0 <= sj < ny and ok[sj][si]):
        return dist, parent
    dist[(si, sj)] = 0.0
    heap = [(0.0, si, sj)]
    steps = [(1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0),
             (1, 1, 1.4142), (1, -1, 1.4142), (-1, 1, 1.4142), (-1, -1, 1.4142)]
    while heap:
        dd, i, j = heapq.heappop(heap)
        if dd > dist.get((i, j), 1e18):
            continue
        for di, dj, c in steps:
            a, b = i + di, j + dj
            if not (0 <= a < nx and 0 <= b < ny and ok[b][a]):
                continue
            if di and dj and not (ok[j][a] and ok[b][i]):
                continue
            nd = dd + c * CELL
            if nd < dist.get((a, b), 1e18):
                dist[(a, b)] = nd
                parent[(a, b)] = (i, j)
                heapq.heappush(heap, (nd, a, b))
    return dist, parent


def cell_distance(dist, p):
    return dist.get((int(p[0] / CELL), int(p[1] / CELL)), math.inf)


def legs(w):
    """The route length of each leg of the task cycle, starting at home."""
    where = {e: (x, y) for e, x, y in w.places}
    cycle = ["home"] + w.task
    out = []
    for a, b in zip(cycle, cycle[1:]):
        dist, _ = route_field(w, where[a])
        out.append(cell_distance(dist, where[b]))
    return out


def start_heading(w):
    """Home's robots face the way the route to the first goal leaves home (the paper's start: facing B)."""
    where = {e: (x, y) for e, x, y in w.places}
    goal, home = where[w.task[0]], where["home"]
    _, parent = route_field(w, goal)
    c = (int(home[0] / CELL), int(home[1] / CELL))
    for _ in range(10):
        if c not in parent:
            break
        c = parent[c]
    tx, ty = (c[0] + 0.5) * CELL, (c[1] + 0.5) * CELL
    return math.atan2(ty - home[1], tx - home[0])


def cropped(w):
    """The world moved to 1 m from the origin, its map no bigger than its free space and 1 m of wall around."""
    x0, y0 = min(r[0] for r in w.free) - 1.0, min(r[1] for r in w.free) - 1.0
    x1, y1 = max(r[2] for r in w.free) + 1.0, max(r[3] for r in w.free) + 1.0
    shift = lambda r: (r[0] - x0, r[1] - y0, r[2] - x0, r[3] - y0)
    w.free, w.blocks = [shift(r) for r in w.free], [shift(r) for r in w.blocks]
    w.places = [(e, x - x0, y - y0) for e, x, y in w.places]
    w.width, w.height = x1 - x0, y1 - y0
    _grids.clear()   # the grid of the uncropped world no longer fits
    return w


def generate(family, seed):
    rng = random.Random("%s-%d" % (family, seed))
    for _ in range(60):
        w = FAMILIES[family](rng)
        if w is None:
            continue
        w = cropped(w)
        route = legs(w)
        if not all(ROUTE_MIN <= r <= ROUTE_MAX for r in route):
            continue
        if family == "strangers":
            w.starts = scatter(rng, w)
            if w.starts is None:
                continue
        return w, route
    raise SystemExit("make_worlds: %s-%d: no world with every leg in [%g, %g] m after 60 draws"
                     % (family, seed, ROUTE_MIN, ROUTE_MAX))


def copy_real(out, seed):
    """A real building: its scenario and map files as checked in; legs from the scenario's first line."""
    name = "real-%d" % seed
    src = os.path.join(HERE, "real", "scenarios", name + ".yaml")
    if not os.path.exists(src):
        raise SystemExit("make_worlds: %s: no such real building (%s)" % (name, src))
    text = open(src).read()
    legs = [float(x) for x in text.split("legs ", 1)[1].split(" m", 1)[0].split()]
    mapname = text.split("map: ../maps/", 1)[1].split(".yaml", 1)[0]
    for f in (mapname + ".yaml", mapname + ".pgm"):
        with open(os.path.join(HERE, "real", "maps", f), "rb") as a, open(os.path.join(out, "maps", f), "wb") as b:
            b.write(a.read())
    with open(os.path.join(out, "scenarios", name + ".yaml"), "w") as f:
        f.write(text)
    return name, legs


def write_world(out, family, seed):
    if family == "real":
        return copy_real(out, seed)
    w, route = generate(family, seed)
    name = "%s-%d" % (family, seed)
    comment = "%s, seed %d: %.1f x %.1f m, legs %s m" % (family, seed, w.width, w.height,
                                                           " ".join("%.1f" % r for r in route))
    write_map(os.path.join(out, "maps"), name, w.width, w.height, w.free, comment, res=0.05, blocks=w.blocks)
    theta = start_heading(w)
    home = next((x, y) for e, x, y in w.places if e == "home")
    with open(os.path.join(out, "scenarios", name + ".yaml"), "w") as f:
        f.write("# Generated by deploy/worlds/make_worlds.py: %s\n" % comment)
        f.write("map: ../maps/%s.yaml\nplaces:\n" % name)
        for e, x, y in w.places:
            f.write("  - {event: %s, x: %.2f, y: %.2f, radius: 1.0}\n" % (e, x, y))
        if w.starts:
            f.write("task: [%s]\nstart_event: \"\"\nlost: {policy: pessimistic}\nrobots:\n" % ", ".join(w.task))
        else:
            f.write("task: [%s]\nstart_event: home\nrobots:\n" % ", ".join(w.task))
        for k, (rname, drift, wheel) in enumerate(ROBOTS):
            x, y, th, start = (w.starts[k] + (0,)) if w.starts else (home[0], home[1], theta, 30 * k)
            f.write("  - {name: %s, x: %.2f, y: %.2f, theta: %.4f, start: %d, drift_deg_per_min: %g, wheel_scale: %g}\n"
                    % (rname, x, y, th, start, drift, wheel))
    return name, route


def read_suite(path):
    worlds = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.split("#")[0].strip()
            if not line:
                continue
            parts = line.split()
            if len(parts) != 2 or parts[0] not in FAMILIES or not parts[1].isdigit():
                raise SystemExit("make_worlds: %s:%d: expected 'FAMILY SEED' with FAMILY one of %s"
                                 % (path, n, ", ".join(FAMILIES)))
            worlds.append((parts[0], int(parts[1])))
    return worlds


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="folder for maps/ and scenarios/")
    ap.add_argument("--suite", default=os.path.join(HERE, "suite.txt"), help="FAMILY SEED per line")
    ap.add_argument("worlds", nargs="*", help="FAMILY-SEED instead of the suite")
    args = ap.parse_args()
    chosen = []
    for name in args.worlds:
        family, _, seed = name.rpartition("-")
        if family not in FAMILIES or not seed.isdigit():
            ap.error("'%s': expected FAMILY-SEED with FAMILY one of %s" % (name, ", ".join(FAMILIES)))
        chosen.append((family, int(seed)))
    chosen = chosen or read_suite(args.suite)
    for sub in ("maps", "scenarios"):
        os.makedirs(os.path.join(args.out, sub), exist_ok=True)
    for family, seed in chosen:
        name, route = write_world(args.out, family, seed)
        print("%-18s legs %s m" % (name, " ".join("%.1f" % r for r in route)), flush=True)


if __name__ == "__main__":
    main()
