"""Metric fields on arrays, as `aniso metric` makes them: each returns the tensors at the
vertices, (n, 3) in the plane or (n, 6) in space (Medit order: m11 m12 m22 [m13 m23 m33])."""
from ._aniso import hessian_metric as hessian
from ._aniso import interface_metric as interface
from ._aniso import intersect_metrics as intersect
from ._aniso import expected_elements
from ._aniso import metric_complexity as complexity
from ._aniso import natural_metric as natural

__all__ = ["hessian", "natural", "interface", "intersect", "complexity", "expected_elements"]
