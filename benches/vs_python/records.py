# The algorithm of records.mod in plain CPython: a list of small objects with x, y, z.
N = 20000


class Pos:
    __slots__ = ("x", "y", "z")

    def __init__(self):
        self.x = 0
        self.y = 0
        self.z = 0


def main():
    pts = [Pos() for _ in range(100)]
    acc = 0
    for rep in range(1, N + 1):
        for k in range(1, 101):
            p = pts[k - 1]
            p.x = (p.x + k) % 1000
            p.y = p.x + rep % 7
            acc = (acc + p.y) % 65521
    print(f"records {acc}")


main()
