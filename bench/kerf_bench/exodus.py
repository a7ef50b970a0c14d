"""A minimal reader of the netCDF classic / 64-bit-offset files that kerf writes (Exodus II),
standard library only. Reads dimensions, variables and their values; enough to pull global,
nodal and element variables out of an output file. (ncdump is used by the stability test to
check a file for NaN independently.)"""
import struct

_TYPES = {1: ("b", 1), 2: ("c", 1), 3: ("h", 2), 4: ("i", 4), 5: ("f", 4), 6: ("d", 8)}
_DIM, _VAR, _ATT = 10, 11, 12


class NetCDF:
    def __init__(self, path):
        with open(path, "rb") as fh:
            self.data = fh.read()
        d = self.data
        if d[:3] != b"CDF" or d[3] not in (1, 2):
            raise ValueError("%s: not a netCDF classic or 64-bit-offset file" % path)
        self.offset_size = 8 if d[3] == 2 else 4
        self.pos = 4
        self.numrecs = self._int()
        self.dims = []  # (name, length); length 0 = the record dimension
        self._list(_DIM, lambda: self.dims.append((self._name(), self._int())))
        self._list(_ATT, self._skip_att)
        self.vars = {}
        self._list(_VAR, self._read_var)
        rec = [v for v in self.vars.values() if v["record"]]
        self.recsize = sum(v["vsize"] for v in rec)
        if len(rec) == 1:  # a single record variable is not padded
            v = rec[0]
            self.recsize = v["count"] * _TYPES[v["type"]][1]

    def _int(self):
        v = struct.unpack(">i", self.data[self.pos:self.pos + 4])[0]
        self.pos += 4
        return v

    def _off(self):
        fmt = ">q" if self.offset_size == 8 else ">i"
        v = struct.unpack(fmt, self.data[self.pos:self.pos + self.offset_size])[0]
        self.pos += self.offset_size
        return v

    def _name(self):
        n = self._int()
        s = self.data[self.pos:self.pos + n].decode("latin-1")
        self.pos += (n + 3) // 4 * 4
        return s

    def _list(self, tag, item):
        t, n = self._int(), self._int()
        if t == 0 and n == 0:
            return
        if t != tag:
            raise ValueError("netCDF header: expected tag %d, got %d" % (tag, t))
        for _ in range(n):
            item()

    def _skip_att(self):
        self._name()
        typ, n = self._int(), self._int()
        size = n * _TYPES[typ][1]
        self.pos += (size + 3) // 4 * 4

    def _read_var(self):
        name = self._name()
        ndims = self._int()
        dimids = [self._int() for _ in range(ndims)]
        self._list(_ATT, self._skip_att)
        typ, vsize, begin = self._int(), self._int(), self._off()
        shape = [self.dims[i][1] for i in dimids]
        record = bool(shape) and shape[0] == 0
        count = 1
        for s in (shape[1:] if record else shape):
            count *= s
        self.vars[name] = dict(type=typ, vsize=vsize, begin=begin, shape=shape, record=record, count=count)

    def dim(self, name):
        for n, v in self.dims:
            if n == name:
                return v if v else self.numrecs
        raise KeyError(name)

    def get(self, name):
        """Values of a variable: a flat list, or for a record variable a list of flat lists."""
        v = self.vars[name]
        code, size = _TYPES[v["type"]]
        n = v["count"]
        if v["type"] == 2:
            fmt = None
        else:
            fmt = ">%d%s" % (n, code)

        def at(off):
            raw = self.data[off:off + n * size]
            return raw if fmt is None else list(struct.unpack(fmt, raw))

        if not v["record"]:
            return at(v["begin"])
        return [at(v["begin"] + r * self.recsize) for r in range(self.numrecs)]

    def names(self, var):
        """The strings of a char array like name_glo_var."""
        v = self.vars[var]
        width = v["shape"][-1]
        raw = self.get(var)
        return [raw[i:i + width].split(b"\0", 1)[0].decode("latin-1").strip() for i in range(0, len(raw), width)]


class Exodus:
    """Times, coordinates, global / nodal / element variables of a kerf output file."""

    def __init__(self, path):
        self.nc = NetCDF(path)
        nc = self.nc
        self.times = nc.get("time_whole") if "time_whole" in nc.vars else []
        self.times = [t[0] for t in self.times]
        self.x = nc.get("coordx") if "coordx" in nc.vars else []
        self.y = nc.get("coordy") if "coordy" in nc.vars else []
        self.z = nc.get("coordz") if "coordz" in nc.vars else []
        self.glo = nc.names("name_glo_var") if "name_glo_var" in nc.vars else []
        self.nod = nc.names("name_nod_var") if "name_nod_var" in nc.vars else []
        self.elem = nc.names("name_elem_var") if "name_elem_var" in nc.vars else []
        self.blocks = sorted(int(k[len("num_el_in_blk"):]) for k, _ in nc.dims if k.startswith("num_el_in_blk"))

    def global_var(self, name):
        """One value per record."""
        k = self.glo.index(name)
        return [rec[k] for rec in self.nc.get("vals_glo_var")]

    def nodal(self, name):
        """Per record, a list with one value per point (in file order)."""
        return self.nc.get("vals_nod_var%d" % (self.nod.index(name) + 1))

    def element(self, name):
        """Per record, one value per point, the blocks concatenated in block order (which is the
        nodal order of kerf's files: one sphere element per point, blocks in order)."""
        k = self.elem.index(name) + 1
        per_block = [self.nc.get("vals_elem_var%deb%d" % (k, b)) for b in self.blocks
                     if ("vals_elem_var%deb%d" % (k, b)) in self.nc.vars]
        return [sum((blk[r] for blk in per_block), []) for r in range(self.nc.numrecs)]
