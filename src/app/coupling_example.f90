! A coupled code in miniature, in Fortran, through moorfarm/moorfarm.f90: it moves the OC4
! platform in surge and reads the mooring loads, as src/app/coupling_example.c does in C (ctest
! compares their outputs line by line).
!   build/src/moorfarm_coupling_example_f farm/oc4_semi.yaml
program coupling_example
  use moorfarm
  implicit none
  type(moorfarm_farm) :: farm
  character(len=4096) :: path
  real(c_double), allocatable :: pose(:, :), loads(:, :)
  real(c_double), parameter :: dt = 0.1d0, pi = 3.14159265358979323846d0
  integer :: ierr, i, n

  path = "farm/oc4_semi.yaml"
  if (command_argument_count() > 0) call get_command_argument(1, path)
  call moorfarm_open(farm, path, ierr)
  if (ierr /= 0) then
    write (0, '(a)') "moorfarm_open: " // moorfarm_error()
    stop 2
  end if
  n = moorfarm_platforms(farm)
  allocate(pose(6, n), loads(6, n))
  pose = 0
  call moorfarm_start(farm, pose, ierr)
  if (ierr /= 0) then
    write (0, '(a)') "moorfarm_start: " // moorfarm_error()
    stop 2
  end if
  write (*, '(a)') "# platform " // moorfarm_name(farm, 1)
  write (*, '(a)') "# t [s]  surge [m]  Fx [N]"
  do i = 1, 1200
    pose(1, :) = 4.0d0 * sin(2.0d0 * pi * i * dt / 60.0d0)
    call moorfarm_advance(farm, pose, dt, ierr)
    if (ierr == 0) call moorfarm_get_loads(farm, loads, ierr)
    if (ierr /= 0) then
      write (0, '(a)') "moorfarm: " // moorfarm_error()
      stop 3
    end if
    if (mod(i, 100) == 0) write (*, '(f6.1, 1x, f9.4, 1x, f12.1)') moorfarm_now(farm), pose(1, 1), loads(1, 1)
  end do
  call moorfarm_close(farm)
end program coupling_example
