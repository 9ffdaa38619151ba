"""The few gl-matrix (glMatrix 3.x) functions the ported tutorials call, with the same
signatures: out-parameter first, column-major Float32Array storage."""
import math

import numpy as np


class mat4:
    @staticmethod
    def create():
        out = np.zeros(16, dtype=np.float32)
        out[0] = out[5] = out[10] = out[15] = 1.0
        return out

    @staticmethod
    def perspective(out, fovy, aspect, near, far):
        f = 1.0 / math.tan(fovy / 2)
        out[:] = 0.0
        out[0] = f / aspect
        out[5] = f
        out[11] = -1.0
        nf = 1.0 / (near - far)
        out[10] = (far + near) * nf
        out[14] = 2.0 * far * near * nf
        return out

    @staticmethod
    def translate(out, a, v):
        m = a.reshape(4, 4).astype(np.float64)  # row i of m = column i of the matrix
        res = m.copy()
        res[3] = m[0] * v[0] + m[1] * v[1] + m[2] * v[2] + m[3]
        out[:] = res.reshape(16)
        return out

    @staticmethod
    def rotate(out, a, rad, axis):
        x, y, z = axis
        length = math.sqrt(x * x + y * y + z * z)
        x, y, z = x / length, y / length, z / length
        s, c = math.sin(rad), math.cos(rad)
        t = 1 - c
        # rotation matrix, columns
        r = np.array([[x * x * t + c, y * x * t + z * s, z * x * t - y * s],
                      [x * y * t - z * s, y * y * t + c, z * y * t + x * s],
                      [x * z * t + y * s, y * z * t - x * s, z * z * t + c]])
        m = a.reshape(4, 4).astype(np.float64)
        res = m.copy()
        for j in range(3):
            res[j] = m[0] * r[j][0] + m[1] * r[j][1] + m[2] * r[j][2]
        out[:] = res.reshape(16)
        return out

    @staticmethod
    def multiply(out, a, b):
        """out = a * b (column-major: b's columns transformed by a)."""
        ma = a.reshape(4, 4).astype(np.float64)  # row i = column i of the matrix
        mb = b.reshape(4, 4).astype(np.float64)
        out[:] = (mb @ ma).reshape(16)
        return out

    @staticmethod
    def ortho(out, left, right, bottom, top, near, far):
        lr, bt, nf = 1 / (left - right), 1 / (bottom - top), 1 / (near - far)
        out[:] = 0.0
        out[0], out[5], out[10], out[15] = -2 * lr, -2 * bt, 2 * nf, 1.0
        out[12], out[13], out[14] = (left + right) * lr, (top + bottom) * bt, \
            (far + near) * nf
        return out

    @staticmethod
    def lookAt(out, eye, center, up):
        e, c, u = (np.asarray(v, np.float64) for v in (eye, center, up))
        z = e - c
        z /= np.linalg.norm(z)
        x = np.cross(u, z)
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        out[:] = [x[0], y[0], z[0], 0, x[1], y[1], z[1], 0, x[2], y[2], z[2], 0,
                  -x @ e, -y @ e, -z @ e, 1]
        return out
