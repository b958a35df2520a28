"""UniMorphGrasp for ROS 2: morphology-aware diffusion grasp planning for any hand."""

__version__ = '0.1.0'
