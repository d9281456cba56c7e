# The algorithm of numeric_loop.mod in plain CPython.
N = 3000000


def main():
    acc = 0
    for i in range(1, N + 1):
        t = i % 1000
        acc = (acc + t * t + 3 * t) % 65521
    print(f"numeric_loop {acc}")


main()
