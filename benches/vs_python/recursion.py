# The algorithm of recursion.mod in plain CPython.
N = 30


def fib(n):
    if n < 2:
        return n
    return fib(n - 1) + fib(n - 2)


print(f"recursion {fib(N)}")
