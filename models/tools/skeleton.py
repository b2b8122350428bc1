"""Kinematics of a generator's joint list, shared by predgait's model generators (make_tinamou.py,
make_coelophysis.py). A joint is (link, parent, name, origin xyz, origin rpy, axes), each axis
(kind, direction, coordinate) applied in order in the frame the ones before it leave; a joint without
axes is welded."""
from vec3 import IDENTITY, add, matmul, matvec, norm, rot, rpy_matrix, scale, sub


def link_poses(joints, q):
    """Link frames in ground, {link: (R, p)}, for a coordinate dict q (missing coordinates 0)."""
    poses = {"ground": (IDENTITY, (0.0, 0.0, 0.0))}
    for link, parent, _, xyz, rpy, axes in joints:
        R, p = poses[parent]
        p = add(p, matvec(R, xyz))
        R = matmul(R, rpy_matrix(*rpy))
        for kind, axis, c in axes:
            val = q.get(c, 0.0)
            if kind == "translation":
                p = add(p, matvec(R, scale(axis, val)))
            else:
                R = matmul(R, rot(axis, val))
        poses[link] = (R, p)
    return poses


def to_ground(poses, link, point):
    R, p = poses[link]
    return add(p, matvec(R, point))


def spanned(joints, links):
    """The coordinates between consecutive path points' links (the tree path between them), in joint order."""
    parent = {j[0]: (j[1], [a[2] for a in j[5]]) for j in joints}

    def chain(link):
        out = [link]
        while link in parent:
            link = parent[link][0]
            out.append(link)
        return out

    coords = []
    for a, b in zip(links, links[1:]):
        ca, cb = chain(a), chain(b)
        common = next(x for x in ca if x in cb)
        for x in ca[:ca.index(common)] + cb[:cb.index(common)]:
            for c in parent[x][1]:
                if c not in coords:
                    coords.append(c)
    order = [a[2] for j in joints for a in j[5]]
    return sorted(coords, key=order.index)


def path_length(joints, points, q):
    """Length of the polyline through the (link, point) path at q."""
    poses = link_poses(joints, q)
    pts = [to_ground(poses, l, p) for l, p in points]
    return sum(norm(sub(b, a)) for a, b in zip(pts, pts[1:]))


def moment_arms(joints, points, q, coords, h=1e-6):
    """r = -dl/dq by central differences, per coordinate."""
    out = {}
    for c in coords:
        qp, qm = dict(q), dict(q)
        qp[c] = q.get(c, 0.0) + h
        qm[c] = q.get(c, 0.0) - h
        out[c] = -(path_length(joints, points, qp) - path_length(joints, points, qm)) / (2 * h)
    return out
