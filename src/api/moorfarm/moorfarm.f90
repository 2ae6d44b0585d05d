! moorfarm's Fortran coupling interface: the C interface (moorfarm/moorfarm_c.h) through
! iso_c_binding, with Fortran strings and arrays. Compile this file with the host (Fortran
! module files belong to one compiler) and link libmoorfarm:
!
!   use moorfarm
!   type(moorfarm_farm) :: farm
!   real(c_double) :: pose(6, 1), loads(6, 1)
!   call moorfarm_open(farm, "farm/oc4_semi.yaml", ierr)   ! ierr /= 0: moorfarm_error() says why
!   pose = 0
!   call moorfarm_start(farm, pose, ierr)                   ! the static equilibrium there
!   call moorfarm_advance(farm, pose, 0.1d0, ierr)          ! lines stepped 0.1 s
!   call moorfarm_get_loads(farm, loads, ierr)              ! force [N], moment [N m] per platform
!   call moorfarm_close(farm)
!
! Poses: surge, sway, heave [m], roll, pitch, yaw [rad] per platform (a column each) from its
! placement; loads: force and moment about the reference point, in the same columns.
! ierr: 0 on success; 1 when moorfarm refused the call (moorfarm_error() says why); 2 when an
! array is not 6 x moorfarm_platforms(farm) and contiguous (nothing was called).
module moorfarm
  use, intrinsic :: iso_c_binding, only: c_ptr, c_null_ptr, c_associated, c_char, c_int, c_double, c_null_char, &
                                         c_f_pointer
  implicit none
  private
  public :: moorfarm_farm, moorfarm_open, moorfarm_close, moorfarm_platforms, moorfarm_name, moorfarm_start, &
            moorfarm_advance, moorfarm_get_loads, moorfarm_now, moorfarm_error, moorfarm_version_text, &
            moorfarm_save_state, moorfarm_restore_state, c_double

  type :: moorfarm_farm
    type(c_ptr) :: handle = c_null_ptr
  end type moorfarm_farm

  interface
    function c_create(farm_file) bind(c, name="moorfarm_create")
      import :: c_ptr, c_char
      character(kind=c_char), intent(in) :: farm_file(*)
      type(c_ptr) :: c_create
    end function c_create
    function c_create_on(farm_file, comm) bind(c, name="moorfarm_create_on")
      import :: c_ptr, c_char, c_int
      character(kind=c_char), intent(in) :: farm_file(*)
      integer(c_int), value :: comm
      type(c_ptr) :: c_create_on
    end function c_create_on
    subroutine c_destroy(c) bind(c, name="moorfarm_destroy")
      import :: c_ptr
      type(c_ptr), value :: c
    end subroutine c_destroy
    function c_platform_count(c) bind(c, name="moorfarm_platform_count")
      import :: c_ptr, c_int
      type(c_ptr), value :: c
      integer(c_int) :: c_platform_count
    end function c_platform_count
    function c_platform_name(c, k) bind(c, name="moorfarm_platform_name")
      import :: c_ptr, c_int
      type(c_ptr), value :: c
      integer(c_int), value :: k
      type(c_ptr) :: c_platform_name
    end function c_platform_name
    function c_init(c, poses) bind(c, name="moorfarm_init")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: c
      real(c_double), intent(in) :: poses(*)
      integer(c_int) :: c_init
    end function c_init
    function c_step(c, poses, dt) bind(c, name="moorfarm_step")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: c
      real(c_double), intent(in) :: poses(*)
      real(c_double), value :: dt
      integer(c_int) :: c_step
    end function c_step
    function c_loads(c, loads) bind(c, name="moorfarm_loads")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: c
      real(c_double), intent(out) :: loads(*)
      integer(c_int) :: c_loads
    end function c_loads
    function c_time(c) bind(c, name="moorfarm_time")
      import :: c_ptr, c_double
      type(c_ptr), value :: c
      real(c_double) :: c_time
    end function c_time
    function c_save(c) bind(c, name="moorfarm_save")
      import :: c_ptr, c_int
      type(c_ptr), value :: c
      integer(c_int) :: c_save
    end function c_save
    function c_restore(c) bind(c, name="moorfarm_restore")
      import :: c_ptr, c_int
      type(c_ptr), value :: c
      integer(c_int) :: c_restore
    end function c_restore
    function c_last_error() bind(c, name="moorfarm_last_error")
      import :: c_ptr
      type(c_ptr) :: c_last_error
    end function c_last_error
    function c_version_string() bind(c, name="moorfarm_version_string")
      import :: c_ptr
      type(c_ptr) :: c_version_string
    end function c_version_string
    function c_strlen(s) bind(c, name="strlen")
      import :: c_ptr, c_int
      type(c_ptr), value :: s
      integer(c_int) :: c_strlen  ! size_t; the texts here are far shorter than 2^31
    end function c_strlen
  end interface

contains

  !> A C string (NUL-terminated, owned by moorfarm) as a Fortran string.
  function from_c(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer :: n, i
    if (.not. c_associated(p)) then
      s = ""
      return
    end if
    n = c_strlen(p)
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = chars(i)
    end do
  end function from_c

  !> Read a farm file (YAML or a MoorDyn deck); ierr = 0 on success. With `comm` (a Fortran
  !> MPI communicator, MPI initialised), the farm is split over its ranks, which all make the
  !> same calls after; without it, this process alone.
  subroutine moorfarm_open(farm, farm_file, ierr, comm)
    type(moorfarm_farm), intent(out) :: farm
    character(len=*), intent(in) :: farm_file
    integer, intent(out) :: ierr
    integer, intent(in), optional :: comm
    if (present(comm)) then
      farm%handle = c_create_on(trim(farm_file) // c_null_char, int(comm, c_int))
    else
      farm%handle = c_create(trim(farm_file) // c_null_char)
    end if
    ierr = merge(0, 1, c_associated(farm%handle))
  end subroutine moorfarm_open

  subroutine moorfarm_close(farm)
    type(moorfarm_farm), intent(inout) :: farm
    if (c_associated(farm%handle)) call c_destroy(farm%handle)
    farm%handle = c_null_ptr
  end subroutine moorfarm_close

  !> The number of platforms the host moves (columns of poses and loads).
  integer function moorfarm_platforms(farm)
    type(moorfarm_farm), intent(in) :: farm
    moorfarm_platforms = c_platform_count(farm%handle)
  end function moorfarm_platforms

  !> Platform k's name, k = 1 .. moorfarm_platforms(farm).
  function moorfarm_name(farm, k) result(name)
    type(moorfarm_farm), intent(in) :: farm
    integer, intent(in) :: k
    character(len=:), allocatable :: name
    name = from_c(c_platform_name(farm%handle, int(k - 1, c_int)))
  end function moorfarm_name

  !> Place the platforms at poses(6, platforms) and solve the static equilibrium.
  subroutine moorfarm_start(farm, poses, ierr)
    type(moorfarm_farm), intent(inout) :: farm
    real(c_double), intent(in) :: poses(:, :)
    integer, intent(out) :: ierr
    ierr = checked(farm, poses)
    if (ierr == 0) ierr = c_init(farm%handle, poses)
  end subroutine moorfarm_start

  !> Advance by dt [s] (a whole number of the farm's solver.dt) while the platforms move
  !> linearly to poses, reached at the end of the step.
  subroutine moorfarm_advance(farm, poses, dt, ierr)
    type(moorfarm_farm), intent(inout) :: farm
    real(c_double), intent(in) :: poses(:, :)
    real(c_double), intent(in) :: dt
    integer, intent(out) :: ierr
    ierr = checked(farm, poses)
    if (ierr == 0) ierr = c_step(farm%handle, poses, dt)
  end subroutine moorfarm_advance

  !> Force [N] and moment about the reference point [N m] the lines exert, loads(6, platforms).
  subroutine moorfarm_get_loads(farm, loads, ierr)
    type(moorfarm_farm), intent(in) :: farm
    real(c_double), intent(out) :: loads(:, :)
    integer, intent(out) :: ierr
    ierr = checked(farm, loads)
    if (ierr == 0) ierr = c_loads(farm%handle, loads)
  end subroutine moorfarm_get_loads

  real(c_double) function moorfarm_now(farm)
    type(moorfarm_farm), intent(in) :: farm
    moorfarm_now = c_time(farm%handle)
  end function moorfarm_now

  !> Keep the state (lines, bodies, time, poses, a multistep scheme's history) to return to:
  !> a predictor-corrector host saves, predicts, restores and corrects.
  subroutine moorfarm_save_state(farm, ierr)
    type(moorfarm_farm), intent(inout) :: farm
    integer, intent(out) :: ierr
    ierr = c_save(farm%handle)
  end subroutine moorfarm_save_state

  !> Back to the saved state (ierr /= 0 without one, or when a line failed since).
  subroutine moorfarm_restore_state(farm, ierr)
    type(moorfarm_farm), intent(inout) :: farm
    integer, intent(out) :: ierr
    ierr = c_restore(farm%handle)
  end subroutine moorfarm_restore_state

  !> Why the last call failed.
  function moorfarm_error() result(text)
    character(len=:), allocatable :: text
    text = from_c(c_last_error())
  end function moorfarm_error

  function moorfarm_version_text() result(text)
    character(len=:), allocatable :: text
    text = from_c(c_version_string())
  end function moorfarm_version_text

  !> 0 when a is 6 x platforms and contiguous (what the C side reads); 2 otherwise.
  integer function checked(farm, a)
    type(moorfarm_farm), intent(in) :: farm
    real(c_double), intent(in) :: a(:, :)
    checked = 0
    if (.not. c_associated(farm%handle)) checked = 2
    if (size(a, 1) /= 6 .or. size(a, 2) /= c_platform_count(farm%handle)) checked = 2
    if (.not. is_contiguous(a)) checked = 2
  end function checked

end module moorfarm
