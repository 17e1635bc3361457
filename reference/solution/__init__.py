"""The four graded components, the course's solution.

The only folder that a handout, a sandbox and an autograder zip leave out.
"""
