"""How the plots look at a frame of run.h5 in either dimension."""
import numpy as np


def side_view(frame):
    """(xz, seen): every particle's (x, z), and which of them a side view
    shows. In 2D all of them; in 3D a slab one spacing thick about the
    centre plane in y, since the side walls would hide the rest."""
    pos = frame["position"][:]
    if pos.shape[1] == 2:
        return pos, np.ones(len(pos), dtype=bool)
    y = pos[:, 1]
    d = float(frame.file.attrs["particles.spacing"][0])
    return pos[:, [0, 2]], np.abs(y - 0.5 * (y.min() + y.max())) < 0.5 * d
