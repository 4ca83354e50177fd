from _record import record

d = {"a": 1}
values = [map(lambda x: x * 2, [1, 2]), filter(None, [0, 1, 2]), zip([1, 2], "ab"), range(3),
          d.keys(), d.values(), d.items()]
record(dict(types=[type(v).__name__ for v in values], values=values))
