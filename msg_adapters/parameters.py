"""Parameter specs of the node's schema (unimorph_grasp_ros.grasp_service.parameters) -> rcl_interfaces messages."""

from __future__ import annotations

from typing import Any

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, ParameterType

TYPES = {'bool': ParameterType.PARAMETER_BOOL, 'integer': ParameterType.PARAMETER_INTEGER,
         'double': ParameterType.PARAMETER_DOUBLE, 'string': ParameterType.PARAMETER_STRING,
         'bool_array': ParameterType.PARAMETER_BOOL_ARRAY, 'integer_array': ParameterType.PARAMETER_INTEGER_ARRAY,
         'double_array': ParameterType.PARAMETER_DOUBLE_ARRAY, 'string_array': ParameterType.PARAMETER_STRING_ARRAY}


def descriptor(spec: Any) -> ParameterDescriptor:
    """The ParameterDescriptor of a grasp_service.parameters.Spec: description, read-only flag, type, range
    (an integer range for integer parameters, a floating-point one for doubles)."""
    d = ParameterDescriptor(description=spec.description, read_only=spec.read_only, type=TYPES[spec.type_name])
    if spec.range is not None:
        lo, hi = spec.range
        if spec.type_name == 'integer':
            d.integer_range = [IntegerRange(from_value=int(lo), to_value=int(hi), step=1)]
        elif spec.type_name == 'double':
            d.floating_point_range = [FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)]
        else:
            raise TypeError(f'range given for non-numeric parameter {spec.name}')
    return d
