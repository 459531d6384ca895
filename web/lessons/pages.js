// The lessons in the lecture's order: one HTML page each in this folder (`<slug>.html`), listed on /lessons/ and
// linked to their neighbours. web/vite.config.js builds every page named here.
export const LESSONS = [
  {
    slug: '01-hierarchies',
    title: 'Hierarchies: links, arcs and joints',
    summary:
      'Articulated figures as trees: nodes, arcs, the attachment transform and the articulation; revolute, prismatic and complex joints.',
  },
  {
    slug: '02-forward-kinematics',
    title: 'Forward kinematics: a depth-first walk',
    summary: 'Drawing a tree by depth-first traversal with a stack of transforms.',
  },
  {
    slug: '03-pose-vector',
    title: 'The pose vector and FK mode',
    summary: 'A pose is a vector of joint values; moving them one by one is forward kinematics.',
  },
  {
    slug: '04-denavit-hartenberg',
    title: 'Denavit–Hartenberg parameters',
    summary: 'Four numbers per joint; the standard and the modified convention describe the same arm.',
  },
  {
    slug: '05-workspace',
    title: 'Workspace: reachable and dextrous',
    summary: 'Where the effector can go, and where it can go in every orientation.',
  },
  {
    slug: '06-analytic-two-link',
    title: 'Analytic IK of the two-link arm',
    summary: 'The closed form: the reachable annulus, both elbows, zero, one or two solutions.',
  },
  {
    slug: '07-pose-interpolation',
    title: 'Pose interpolation',
    summary: 'Interpolating pose vectors moves the effector on a curve, not on a line.',
  },
  {
    slug: '08-jacobian',
    title: 'The Jacobian',
    summary: 'The matrix of partial derivatives: its columns, singular values and the manipulability ellipse.',
  },
  {
    slug: '09-inverse-and-singular-poses',
    title: 'J⁻¹ and singular poses',
    summary: 'Inverting the Jacobian, and the poses where the inverse does not exist.',
  },
  {
    slug: '10-pseudoinverse',
    title: 'The pseudoinverse',
    summary: 'Redundant arms: J⁺ by the LU route for β, and by the SVD.',
  },
  {
    slug: '11-step-size',
    title: 'Step size and Euler integration',
    summary: 'The Jacobian changes as the arm moves: Euler steps, step size h and the clamp.',
  },
  {
    slug: '12-null-space',
    title: 'Null-space control',
    summary: 'Self-motion that adds nothing at the effector, biased toward a rest pose with gains α.',
  },
  {
    slug: '13-damped-least-squares',
    title: 'Damped least squares near a singularity',
    summary: 'Near a singularity the pseudoinverse jumps; damping keeps the steps small.',
  },
  {
    slug: '14-ccd-and-fabrik',
    title: 'CCD and FABRIK',
    summary: 'Two solvers without a Jacobian: one joint at a time, and reaching back and forth.',
  },
  {
    slug: '15-real-time',
    title: 'Real time: a tree following moving targets',
    summary: 'A many-joint tree solved every frame while its targets move.',
  },
];
