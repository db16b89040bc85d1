format: jb-book
root: book/intro
parts:
  - caption: Before you start
    chapters:
      - file: notebooks/00_quick_start
      - file: book/conventions
      - file: notebooks/00_playground
  - caption: Objects and their motion
    numbered: true
    chapters:
      - file: notebooks/01_objects
      - file: notebooks/02_transformations
  - caption: Rotation matrices and Euler angles
    numbered: true
    chapters:
      - file: notebooks/03_rotation_matrices
      - file: notebooks/04_euler_angles
      - file: notebooks/05_gimbal_lock
      - file: notebooks/06_interpolation_problem
  - caption: Quaternions
    numbered: true
    chapters:
      - file: notebooks/07_axis_angle
      - file: notebooks/08_quaternion_algebra
      - file: notebooks/09_rotating_with_quaternions
      - file: notebooks/10_slerp
      - file: notebooks/11_conventions
  - caption: Rotations at work
    numbered: true
    chapters:
      - file: notebooks/12_parametrizations
      - file: notebooks/13_splines
      - file: notebooks/14_kinematics
      - file: notebooks/15_estimation
  - caption: The verdict
    numbered: true
    chapters:
      - file: notebooks/16_audit
      - file: notebooks/17_comparison
      - file: notebooks/18_verdict
  - caption: Reference
    chapters:
      - file: book/glossary
      - file: book/api
      - file: book/contributing
      - file: book/bibliography
