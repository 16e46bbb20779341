"""Flight.plot(): a quick look with matplotlib, imported only when asked
for, so that the package works without it."""

__all__ = ["plot_flight"]

# (column, label) of each panel; the body rates share the last one.
_PANELS = [
    ("altitude", "altitude"),
    ("speed", "speed"),
    ("mach", "Mach"),
    ("dynamic_pressure", "dynamic pressure"),
    ("angle_of_attack", "angle of attack"),
    (("omega1", "omega2", "omega3"), "body rates"),
]


def _check_columns(traj):
    """ValueError naming the columns of the panels that [output] columns
    left out of the trajectory (numpy would say only 'no field of name'
    of the first, with half a figure drawn)."""
    need = ["time"] + [c for col, _ in _PANELS
                       for c in (col if isinstance(col, tuple) else (col,))]
    missing = [c for c in need if c not in traj.dtype.names]
    if missing:
        raise ValueError("Flight.plot() needs the trajectory columns %s; "
                         "this flight's [output] columns leave out %s" %
                         (" ".join(need), " ".join(missing)))


def _pyplot(show):
    try:
        import matplotlib
    except ImportError:
        raise ImportError("Flight.plot() needs matplotlib "
                          "(apt-get install python3-matplotlib)") from None
    if show is False:
        # No window wanted: draw off screen whatever the default backend.
        import matplotlib.figure
        return None, matplotlib.figure.Figure
    import matplotlib.pyplot as plt
    return plt, plt.figure


def plot_flight(flight, path=None, show=None, title=None):
    """Altitude, speed, Mach, dynamic pressure, angle of attack and body
    rates of flight.trajectory against time, in six panels.  path: save the
    figure there (the format from its extension).  show: True opens a
    window (plt.show()); None (the default) leaves that to the caller;
    False never touches pyplot.  Returns the Figure."""
    traj = flight.trajectory
    if traj is None:
        raise ValueError("this flight was flown without a trajectory "
                         "(trajectory=False)")
    _check_columns(traj)
    plt, figure = _pyplot(show)
    fig = figure(figsize=(10, 9))
    units = flight.units
    t = traj["time"]
    axes = fig.subplots(3, 2, sharex=True)
    for ax, (col, label) in zip(axes.ravel(), _PANELS):
        cols = col if isinstance(col, tuple) else (col,)
        for c in cols:
            ax.plot(t, traj[c], label=c if len(cols) > 1 else None)
        unit = units[cols[0]]
        ax.set_ylabel("%s [%s]" % (label, unit) if unit else label)
        ax.grid(True, alpha=0.3)
        if len(cols) > 1:
            ax.legend(loc="best", fontsize="small")
        for e in flight.events:
            ax.axvline(e.time, color="grey", linestyle=":", linewidth=0.8)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title or "%s: %s" % (flight.config, flight.status))
    fig.tight_layout()
    if path is not None:
        fig.savefig(path)
    if show and plt is not None:
        plt.show()
    return fig
