"""The base class of planners written in Python."""


class Planner:
    """A local planner in Python: one instance per episode.

    Subclass it and set, as class attributes:
      name         the planner type, as suites and reports name it
                   (default: the class's name)
      description  one line for `povbench planners`
      params       {name: (default, min, max, doc)}: numeric parameters a
                   suite entry may set; the instance is made with them as
                   keyword arguments

    The harness calls reset(context) once before the first tick, then
    act(obs) at every control tick. act() returns (v, omega): forward
    velocity (m/s) and yaw rate (rad/s) within the robot's limits. An
    exception in act() ends the episode as planner_error with the
    traceback's last line as its reason; the run goes on.
    """

    name = None
    description = "A planner in Python"
    params = {}

    def __init__(self, **params):
        self.params = dict(params)

    def needs(self):
        """The images act() reads: any of "mask", "labels", "depth"."""
        return ("mask",)

    def reset(self, context):
        """A new episode: context.camera, context.robot, context.control_dt."""
        self.context = context

    def act(self, obs):
        """(v, omega) for this tick. obs.mask, obs.labels and obs.depth are
        read-only numpy views valid during this call only; obs.goal is the
        goal in the body frame; obs.trace, when not None, takes what to draw.
        """
        raise NotImplementedError
